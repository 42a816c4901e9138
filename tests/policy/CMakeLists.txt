# The coupling-matrix policies: the one-sided Jacobi SVD, the thresholds, and the contract (a fourth
# policy written in the test file itself).
vereshchagin_add_test_executable(policy_tests SOURCES one_sided_jacobi_test.cpp thresholds_test.cpp custom_policy_test.cpp)
