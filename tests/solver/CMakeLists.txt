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
  kdl_crosscheck_test.cpp
  floating_base_oracle_test.cpp
  fixed_rows_test.cpp)

# The soak program (soak.cpp): 10,000 random solves under ctest; run it by hand with 10⁶.
add_executable(vereshchagin_soak soak.cpp)
target_link_libraries(vereshchagin_soak PRIVATE vereshchagin_test_support)
vereshchagin_target_warnings(vereshchagin_soak)
add_test(NAME solver.soak_10000 COMMAND vereshchagin_soak 10000 1)

# Threads sharing one model (threads_test.cpp): its own program, so that the tsan preset builds and runs
# it alone under ThreadSanitizer.
find_package(Threads REQUIRED)
vereshchagin_add_test_executable(threads_tests SOURCES threads_test.cpp LIBRARIES Threads::Threads)
