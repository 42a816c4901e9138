# Model building, random models, kinematics, Jacobians, RNEA, CRBA and ABA: one executable.
vereshchagin_add_test_executable(algorithms_tests
  SOURCES
    model_builder_test.cpp
    random_model_test.cpp
    dynamics_test.cpp
    kinematics_test.cpp
    no_allocation_test.cpp
    scalar_types_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/no_allocation.cpp
  LIBRARIES GTest::gmock)
# support/... headers live in tests/.
target_include_directories(algorithms_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Eigen's run-time allocation check, for every translation unit of this program (see no_allocation.hpp).
target_compile_definitions(algorithms_tests PRIVATE EIGEN_RUNTIME_NO_MALLOC)
