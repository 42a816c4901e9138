# The spatial-algebra core.
vereshchagin_add_test_executable(spatial_tests SOURCES
  motion_force_test.cpp
  transform_test.cpp
  inertia_test.cpp
  rotation_test.cpp
  autodiff_test.cpp
  no_allocation_test.cpp)
