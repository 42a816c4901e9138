# The coupling-matrix policies: the one-sided Jacobi SVD, the thresholds, the contract (a fourth
# policy written in the test file itself), and Svd's warm start (with double and with AutoDiff).
vereshchagin_add_test_executable(policy_tests SOURCES one_sided_jacobi_test.cpp thresholds_test.cpp custom_policy_test.cpp
                                 svd_warm_start_test.cpp svd_warm_start_autodiff_test.cpp)
