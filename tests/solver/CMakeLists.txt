# The hybrid-dynamics solver and its coupling policies: one executable, solver_tests.
#
# Compile time: HybridDynamics<double, Policy> is instantiated only in solver_instantiations.cpp, behind
# a virtual interface (test::AnySolver; `extern template` does not stop GCC from instantiating inline
# members elsewhere); the oracle and the generators are compiled once (solver_test_support.cpp);
# AutoDiff appears only in autodiff_test.cpp (one policy).

set(solver_test_sources
  solver_instantiations.cpp
  solver_test_support.cpp
  oracle_test.cpp
  one_sided_jacobi_test.cpp
  tree_test.cpp
  singular_test.cpp
  kdl_reference_test.cpp
  thresholds_test.cpp
  no_allocation_test.cpp
  autodiff_test.cpp
  kdl_crosscheck_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/no_allocation.cpp)
set(solver_test_libraries "")
# Eigen's run-time allocation check, for every translation unit of this program (see no_allocation.hpp).
set(solver_test_definitions EIGEN_RUNTIME_NO_MALLOC)
set(solver_test_system_includes "")

# robots/kuka_lwr.urdf through the loader when it is built (else the same arm is built in code).
if(TARGET vereshchagin::urdf)
  list(APPEND solver_test_libraries vereshchagin::urdf)
  list(APPEND solver_test_definitions VERESHCHAGIN_HAVE_URDF=1)
endif()

# The live comparison with KDL's ChainHdSolver_Vereshchagin (kdl_crosscheck_test.cpp skips without it).
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  message(STATUS "Solver tests: KDL cross-check enabled (orocos_kdl ${orocos_kdl_VERSION})")
  list(APPEND solver_test_libraries ${orocos_kdl_LIBRARIES})
  list(APPEND solver_test_definitions VERESHCHAGIN_HAVE_KDL=1)
  set(solver_test_system_includes ${orocos_kdl_INCLUDE_DIRS})
else()
  message(STATUS "Solver tests: KDL cross-check skipped (orocos_kdl not found)")
endif()

vereshchagin_add_test_executable(solver_tests SOURCES ${solver_test_sources} LIBRARIES ${solver_test_libraries})
# support/... headers live in tests/.
target_include_directories(solver_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(solver_tests PRIVATE ${solver_test_definitions})
if(solver_test_system_includes)
  target_include_directories(solver_tests SYSTEM PRIVATE ${solver_test_system_includes})
endif()
