vereshchagin_add_test_executable(diagnostics_tests
  SOURCES diagnostics_test.cpp
  LIBRARIES vereshchagin::urdf)
