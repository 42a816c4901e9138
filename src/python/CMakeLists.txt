# The Python module `vereshchagin` (docs/python.md): pybind11 2.10 (Debian's pybind11-dev) and numpy
# (python3-numpy), for one interpreter chosen deterministically:
#   1. Python_EXECUTABLE, when given (-DPython_EXECUTABLE=...); it must be able to import numpy;
#   2. else Debian's /usr/bin/python3 if it imports numpy (pybind11-dev and python3-numpy belong to it);
#   3. else the first python3 on PATH that imports numpy.
# (A python3 first on PATH, e.g. from pyenv, is often another interpreter without numpy: it is not used.)
# When something is missing the module is skipped with one line saying what, and the rest builds.
# Sets VERESHCHAGIN_PYTHON_MODULE (ON when the target exists) and VERESHCHAGIN_PYTHON_EXECUTABLE in the
# parent scope for tests/python.

set(VERESHCHAGIN_PYTHON_MODULE OFF PARENT_SCOPE)

macro(vereshchagin_python_off why)
  message(STATUS "Python module OFF: ${why} (VERESHCHAGIN_BUILD_PYTHON=OFF silences this)")
  return()
endmacro()

if(NOT TARGET vereshchagin::urdf)
  vereshchagin_python_off("it needs the URDF loader (VERESHCHAGIN_WITH_URDF=ON)")
endif()
if(VERESHCHAGIN_SANITIZE)
  # An instrumented extension cannot be loaded into the uninstrumented interpreter.
  vereshchagin_python_off("sanitizer build")
endif()

function(vereshchagin_python_has_numpy interpreter result)
  execute_process(COMMAND "${interpreter}" -c "import numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(rc EQUAL 0)
    set(${result} ON PARENT_SCOPE)
  else()
    set(${result} OFF PARENT_SCOPE)
  endif()
endfunction()

if(Python_EXECUTABLE)
  vereshchagin_python_has_numpy("${Python_EXECUTABLE}" has_numpy)
  if(NOT has_numpy)
    vereshchagin_python_off("${Python_EXECUTABLE} (Python_EXECUTABLE) cannot import numpy")
  endif()
else()
  set(candidates)
  if(EXISTS /usr/bin/python3)
    list(APPEND candidates /usr/bin/python3)
  endif()
  find_program(VERESHCHAGIN_PATH_PYTHON3 python3)
  if(VERESHCHAGIN_PATH_PYTHON3)
    list(APPEND candidates "${VERESHCHAGIN_PATH_PYTHON3}")
  endif()
  set(chosen "")
  foreach(candidate IN LISTS candidates)
    vereshchagin_python_has_numpy("${candidate}" has_numpy)
    if(has_numpy)
      set(chosen "${candidate}")
      break()
    endif()
  endforeach()
  if(NOT chosen)
    vereshchagin_python_off("no Python 3 interpreter that can import numpy (apt-get install python3-numpy python3-dev pybind11-dev)")
  endif()
  set(Python_EXECUTABLE "${chosen}" CACHE FILEPATH "The Python interpreter the vereshchagin module is built for")
endif()

find_package(Python 3.7 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python_Development.Module_FOUND)
  vereshchagin_python_off("no Python development headers for ${Python_EXECUTABLE} (apt-get install python3-dev)")
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  vereshchagin_python_off("pybind11 not found (apt-get install pybind11-dev)")
endif()

# NO_EXTRAS: no link-time optimisation (clang with GNU ld has no LTO plugin) and no stripping.
pybind11_add_module(vereshchagin_python MODULE NO_EXTRAS
  module.cpp common.cpp model.cpp constraints.cpp solver.cpp solver_policies.cpp)
set_target_properties(vereshchagin_python PROPERTIES
  OUTPUT_NAME vereshchagin
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)   # PYTHONPATH for the tests
target_link_libraries(vereshchagin_python PRIVATE vereshchagin::urdf ${CMAKE_DL_LIBS})
# The solvers and algorithms for double come precompiled (vereshchagin/precompiled.hpp): from the
# project's library when it is built, else compiled into the module.
if(TARGET vereshchagin::precompiled)
  target_link_libraries(vereshchagin_python PRIVATE vereshchagin::precompiled)
else()
  target_sources(vereshchagin_python PRIVATE ${VERESHCHAGIN_PRECOMPILED_SOURCES})
endif()
# Product code: optimised whatever the build type (the test preset's -O0 is for test programs only).
if(NOT CMAKE_BUILD_TYPE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(vereshchagin_python PRIVATE -O2)
endif()
vereshchagin_target_warnings(vereshchagin_python)

# Installed into the prefix's site-packages (lib/python3.X/site-packages under CMAKE_INSTALL_PREFIX).
execute_process(
  COMMAND "${Python_EXECUTABLE}" -c
          "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'base': '', 'platbase': ''}).lstrip('/'))"
  OUTPUT_VARIABLE site_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT site_dir)
  set(site_dir "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages")
endif()
set(VERESHCHAGIN_PYTHON_INSTALL_DIR "${site_dir}" CACHE STRING
    "Where cmake --install puts the Python module (relative to CMAKE_INSTALL_PREFIX)")
install(TARGETS vereshchagin_python LIBRARY DESTINATION ${VERESHCHAGIN_PYTHON_INSTALL_DIR})

message(STATUS "Python module ON: for ${Python_EXECUTABLE} (Python ${Python_VERSION}), pybind11 ${pybind11_VERSION}, "
               "installed into <prefix>/${VERESHCHAGIN_PYTHON_INSTALL_DIR}")
set(VERESHCHAGIN_PYTHON_MODULE ON PARENT_SCOPE)
set(VERESHCHAGIN_PYTHON_EXECUTABLE "${Python_EXECUTABLE}" PARENT_SCOPE)
