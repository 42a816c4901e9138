cmake_minimum_required(VERSION 3.16)
project(vereshchagin VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only Popov-Vereshchagin hybrid dynamics with compile-time coupling-matrix policies")

# Tests, benchmarks, the CLI and URDF support are ON by default only when this is the top-level project,
# so a parent project that adds us with add_subdirectory gets just the header-only target.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(VERESHCHAGIN_TOP_LEVEL ON)
else()
  set(VERESHCHAGIN_TOP_LEVEL OFF)
endif()
option(VERESHCHAGIN_BUILD_TESTS "Build the GoogleTest suite" ${VERESHCHAGIN_TOP_LEVEL})
option(VERESHCHAGIN_BUILD_BENCHMARKS "Build the Google Benchmark suite" OFF)
option(VERESHCHAGIN_BUILD_CLI "Build the vereshchagin command-line program" ${VERESHCHAGIN_TOP_LEVEL})
option(VERESHCHAGIN_WITH_URDF "Build the URDF loader (vereshchagin::urdf, needs urdfdom)" ${VERESHCHAGIN_TOP_LEVEL})
option(VERESHCHAGIN_WARNINGS_AS_ERRORS "Treat compiler warnings in our own targets as errors" OFF)
option(VERESHCHAGIN_BUILD_PRECOMPILED "Build and install vereshchagin::precompiled (the heavy templates for double, compiled once)" OFF)
# A sanitizer build (the `sanitize` preset sets the flags): tests that link uninstrumented third-party
# libraries (KDL) are skipped with a message.
option(VERESHCHAGIN_SANITIZE "This is a sanitizer build" OFF)
option(VERESHCHAGIN_BUILD_FUZZERS "Build the libFuzzer programs of tests/fuzz (clang; the fuzz preset)" OFF)
# --- Python module (src/python, docs/python.md): skipped with a message when pybind11 or numpy is missing.
option(VERESHCHAGIN_BUILD_PYTHON "Build the Python module (pybind11, and an interpreter with numpy)" ${VERESHCHAGIN_TOP_LEVEL})
# --- end Python module

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/vereshchaginWarnings.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(vereshchagin INTERFACE)
add_library(vereshchagin::vereshchagin ALIAS vereshchagin)
target_include_directories(vereshchagin INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(vereshchagin INTERFACE cxx_std_17)
target_link_libraries(vereshchagin INTERFACE Eigen3::Eigen)

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS vereshchagin EXPORT vereshchaginTargets)
set(VERESHCHAGIN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/vereshchagin)
install(EXPORT vereshchaginTargets NAMESPACE vereshchagin:: DESTINATION ${VERESHCHAGIN_CMAKE_DIR})

# The explicit instantiations of vereshchagin/precompiled.hpp: vereshchagin::precompiled, built for
# users who ask for it, and for our own tests and program (which then compile much faster).
set(VERESHCHAGIN_PRECOMPILED_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/precompiled/model_and_algorithms.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/precompiled/policy_core.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/precompiled/svd.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/precompiled/ldlt_rank_one.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/precompiled/rrqr.cpp)

add_subdirectory(src)
# --- Python module (before tests/, which read VERESHCHAGIN_PYTHON_MODULE)
set(VERESHCHAGIN_PYTHON_MODULE OFF)
if(VERESHCHAGIN_BUILD_PYTHON)
  add_subdirectory(src/python)
endif()
# --- end Python module

configure_package_config_file(cmake/vereshchaginConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/vereshchaginConfig.cmake
  INSTALL_DESTINATION ${VERESHCHAGIN_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vereshchaginConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vereshchaginConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/vereshchaginConfigVersion.cmake
        DESTINATION ${VERESHCHAGIN_CMAKE_DIR})

if(VERESHCHAGIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VERESHCHAGIN_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(VERESHCHAGIN_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
