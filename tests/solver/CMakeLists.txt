# The hybrid-dynamics solver with every policy, through test::AnySolver (support/): the dense KKT
# oracle, trees, singular and infeasible tasks, KDL's reference numbers and a live KDL cross-check,
# AutoDiff, reuse (bit for bit like a fresh solver), hostile input and no allocation.
vereshchagin_add_test_executable(solver_tests KDL SOURCES
  oracle_test.cpp
  reuse_test.cpp
  hostile_input_test.cpp
  tree_test.cpp
  singular_test.cpp
  kdl_reference_test.cpp
  no_allocation_test.cpp
  autodiff_test.cpp
  kdl_crosscheck_test.cpp)
