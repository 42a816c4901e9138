# One executable for the whole spatial-algebra core (header-only templates compile slowly).
#
# EIGEN_RUNTIME_NO_MALLOC is defined for every translation unit of the executable, not only for
# no_allocation_test.cpp: a program whose translation units disagree on it has two definitions of
# Eigen's inline allocation functions (ODR violation). It costs nothing while no guard is active.
vereshchagin_add_test_executable(spatial_tests SOURCES
  motion_force_test.cpp
  transform_test.cpp
  inertia_test.cpp
  rotation_test.cpp
  autodiff_test.cpp
  no_allocation_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/no_allocation.cpp)
target_include_directories(spatial_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(spatial_tests PRIVATE EIGEN_RUNTIME_NO_MALLOC)
