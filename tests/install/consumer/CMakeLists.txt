# A downstream project: finds the installed package and builds against it.
cmake_minimum_required(VERSION 3.16)
project(vereshchagin_consumer LANGUAGES CXX)

find_package(vereshchagin 0.1 REQUIRED)
if(NOT vereshchagin_DIR MATCHES "^${EXPECTED_PREFIX}")
  message(FATAL_ERROR "found vereshchagin at ${vereshchagin_DIR}, not in the test prefix ${EXPECTED_PREFIX}")
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE vereshchagin::vereshchagin)

if(EXPECT_URDF)
  find_package(vereshchagin 0.1 REQUIRED COMPONENTS urdf)
  target_link_libraries(consumer PRIVATE vereshchagin::urdf)
  target_compile_definitions(consumer PRIVATE CONSUMER_WITH_URDF=1)
endif()
