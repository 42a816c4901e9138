# The singularity report: rank agreement with the Jacobian, lost directions per set, words.
vereshchagin_add_test_executable(diagnostics_tests SOURCES diagnostics_test.cpp)
