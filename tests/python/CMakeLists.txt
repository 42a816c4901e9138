# The Python module's tests: pytest files, each one ctest test "python.<file>", run with the
# interpreter the module was built for (src/python/CMakeLists.txt), the module's directory on
# PYTHONPATH and the `vereshchagin` program passed in for the agreement tests. No bytecode and no
# pytest cache are written into the source tree.

if(NOT VERESHCHAGIN_PYTHON_MODULE)
  return()  # src/python said why
endif()
set(python ${VERESHCHAGIN_PYTHON_EXECUTABLE})
execute_process(COMMAND ${python} -c "import pytest" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(STATUS "Python tests skipped: ${python} cannot import pytest (apt-get install python3-pytest)")
  return()
endif()

set(environment
  "PYTHONPATH=$<TARGET_FILE_DIR:vereshchagin_python>:${CMAKE_CURRENT_SOURCE_DIR}"
  PYTHONDONTWRITEBYTECODE=1
  VERESHCHAGIN_SOURCE_DIR=${PROJECT_SOURCE_DIR})
if(TARGET vereshchagin_cli)
  list(APPEND environment "VERESHCHAGIN_CLI=$<TARGET_FILE:vereshchagin_cli>")
endif()

# python_test(<file stem> [TIMEOUT <s>] [ENVIRONMENT <VAR=value>...])
function(python_test stem)
  cmake_parse_arguments(T "" "TIMEOUT" "ENVIRONMENT" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  add_test(NAME python.${stem}
           COMMAND ${CMAKE_COMMAND} -E env ${environment} ${T_ENVIRONMENT}
                   ${python} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${stem}.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.${stem} PROPERTIES TIMEOUT ${T_TIMEOUT})
endfunction()

python_test(cli_agreement)
python_test(model)
python_test(batch)
python_test(pickle)
python_test(errors)
python_test(floating_base)
python_test(warm_start)
python_test(examples)

# No allocation inside compute(): the C++ tests' counting allocator, preloaded into the interpreter
# (glibc; src/python/module.cpp finds its counter). Built here as a shared library from the same file.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_library(vereshchagin_python_allocation_counter SHARED ${PROJECT_SOURCE_DIR}/tests/support/no_allocation.cpp)
  target_include_directories(vereshchagin_python_allocation_counter PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_features(vereshchagin_python_allocation_counter PRIVATE cxx_std_17)
  vereshchagin_target_warnings(vereshchagin_python_allocation_counter)
  python_test(no_allocation ENVIRONMENT "LD_PRELOAD=$<TARGET_FILE:vereshchagin_python_allocation_counter>"
                                        VERESHCHAGIN_REQUIRE_ALLOCATION_COUNTER=1)
else()
  message(STATUS "python.no_allocation skipped: the allocation counter is preloaded with LD_PRELOAD (Linux)")
endif()

# Dask distributed (python3-distributed): a local cluster of 2 worker processes on 127.0.0.1.
execute_process(COMMAND ${python} -c "import distributed" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(rc EQUAL 0)
  python_test(dask TIMEOUT 240)
else()
  message(STATUS "python.dask skipped: ${python} cannot import distributed (apt-get install python3-distributed)")
endif()
