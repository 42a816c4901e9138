# The test suite: few executables (header-only templates compile slowly), every GoogleTest case
# registered with ctest.

find_package(GTest REQUIRED)
include(GoogleTest)

# vereshchagin_add_test_executable(NAME SOURCES src... [LIBRARIES lib...])
function(vereshchagin_add_test_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE vereshchagin::vereshchagin GTest::gtest GTest::gtest_main ${ARG_LIBRARIES})
  target_compile_definitions(${name} PRIVATE VERESHCHAGIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  vereshchagin_target_warnings(${name})
  # Prefixed with the executable ("solver_tests.Oracle.Chains"), so `ctest -R solver` selects a suite.
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

add_subdirectory(spatial)     # spatial algebra
add_subdirectory(algorithms)  # model, kinematics, Jacobians, RNEA, CRBA, ABA
if(VERESHCHAGIN_WITH_URDF)
  add_subdirectory(urdf)      # URDF loading, robots/, KDL cross-checks
  add_subdirectory(diagnostics)  # singularity report, rank agreement
  add_subdirectory(cli)      # the vereshchagin program end to end (tests/cli/tasks)
endif()
add_subdirectory(solver)      # hybrid dynamics, policies, diagnostics

# The package installs into a temporary prefix and a tiny consumer project builds against it with
# find_package, exactly as a downstream user would.
add_test(NAME install.find_package_consumer
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DEXPECT_URDF=${VERESHCHAGIN_WITH_URDF}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_and_consume.cmake)
