# Building and validating models, random models, chains and subtrees.
vereshchagin_add_test_executable(model_tests SOURCES model_builder_test.cpp random_model_test.cpp joint_kind_test.cpp
                                 LIBRARIES GTest::gmock)
