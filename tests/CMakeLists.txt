# The test suite: one executable per directory (each mirrors a directory of include/), every
# GoogleTest case registered with ctest as "<executable>.<suite>.<test>", so `ctest -R solver`
# selects a directory.
#
# Compile time: the heavy templates for double (the algorithms, the model builder, the solver with
# each policy and its report) are compiled once, in vereshchagin::precompiled; every test includes
# vereshchagin/precompiled.hpp (through support/), whose `extern template` declarations keep them out
# of the test files.

find_package(GTest REQUIRED)
include(GoogleTest)
set(VERESHCHAGIN_TEST_CXX_FLAGS "" CACHE STRING "Extra flags for the test programs' own sources (the test preset: -O0)")

# KDL (liborocos-kdl-dev) for the optional cross-checks. Sanitizer builds skip them: Debian's KDL is
# not instrumented and its allocations conflict with Eigen's in ASan mode.
set(VERESHCHAGIN_TEST_KDL OFF)
if(NOT VERESHCHAGIN_SANITIZE)
  find_package(orocos_kdl QUIET)
  if(orocos_kdl_FOUND)
    set(VERESHCHAGIN_TEST_KDL ON)
  endif()
endif()

# Everything the test programs share, compiled once (support/no_allocation.cpp counts every heap
# allocation of a test program, operator new and malloc, so it is linked into all of them).
add_library(vereshchagin_test_support STATIC
  support/no_allocation.cpp
  support/solver_test_support.cpp
  support/solver_instantiations.cpp)
target_include_directories(vereshchagin_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vereshchagin_test_support PUBLIC vereshchagin::vereshchagin vereshchagin::precompiled GTest::gtest)
target_compile_definitions(vereshchagin_test_support PUBLIC VERESHCHAGIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET vereshchagin::urdf)
  target_link_libraries(vereshchagin_test_support PUBLIC vereshchagin::urdf)
  target_compile_definitions(vereshchagin_test_support PUBLIC VERESHCHAGIN_HAVE_URDF=1)
endif()
vereshchagin_target_warnings(vereshchagin_test_support)

# vereshchagin_add_test_executable(NAME SOURCES src... [LIBRARIES lib...] [KDL])
#   KDL: compile and link against orocos_kdl when it is found (defines VERESHCHAGIN_HAVE_KDL).
function(vereshchagin_add_test_executable name)
  cmake_parse_arguments(ARG "KDL" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE vereshchagin_test_support GTest::gtest GTest::gtest_main ${ARG_LIBRARIES})
  if(ARG_KDL AND VERESHCHAGIN_TEST_KDL)
    target_compile_definitions(${name} PRIVATE VERESHCHAGIN_HAVE_KDL=1)
    target_include_directories(${name} SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
    target_link_libraries(${name} PRIVATE ${orocos_kdl_LIBRARIES})
  endif()
  vereshchagin_target_warnings(${name})
  # The test preset compiles the test programs' own files at -O0 (VERESHCHAGIN_TEST_CXX_FLAGS): the code
  # under test, vereshchagin::precompiled and the support library, keeps the build's optimisation.
  target_compile_options(${name} PRIVATE ${VERESHCHAGIN_TEST_CXX_FLAGS})
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

add_subdirectory(spatial)      # spatial algebra
add_subdirectory(model)        # model building, random models, chains and subtrees
add_subdirectory(algorithms)   # kinematics, Jacobians, RNEA, CRBA, ABA
add_subdirectory(policy)       # the coupling policies and their contract
add_subdirectory(solver)       # hybrid dynamics
if(VERESHCHAGIN_WITH_URDF)
  add_subdirectory(diagnostics)  # singularity report, rank agreement
  add_subdirectory(io)           # URDF loading, robots/, KDL cross-checks
  add_subdirectory(cli)          # the vereshchagin program end to end (tests/cli/tasks)
  add_subdirectory(python)       # the Python module (pytest under ctest; skipped when it is not built)
  if(NOT VERESHCHAGIN_BUILD_FUZZERS)
    add_subdirectory(fuzz)       # the fuzz targets replayed over their seeds and regressions
  endif()
endif()
add_subdirectory(repository)   # the repository itself: no absolute paths, no references outside it

# The package installs into a temporary prefix and a tiny consumer project builds against it with
# find_package, exactly as a downstream user would.
add_test(NAME install.find_package_consumer
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -DEXPECT_URDF=${VERESHCHAGIN_WITH_URDF}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_and_consume.cmake)
