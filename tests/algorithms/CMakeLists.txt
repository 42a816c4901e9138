# Kinematics, Jacobians, RNEA, CRBA and ABA, in double, float and AutoDiff.
vereshchagin_add_test_executable(algorithms_tests SOURCES
  dynamics_test.cpp
  kinematics_test.cpp
  input_check_test.cpp
  no_allocation_test.cpp
  scalar_types_test.cpp
  floating_base_test.cpp
  LIBRARIES GTest::gmock)
