# URDF loader tests (robots/, robots/malformed/, inline documents) and, where KDL is installed, the
# independent KDL cross-check of FK, RNEA, the mass matrix and ABA on the same files. Every test suite
# name starts with "urdf_" so that `ctest -R urdf` (case-sensitive) selects exactly these tests.

set(urdf_test_sources urdf_loader_test.cpp)
set(urdf_test_libraries vereshchagin::urdf)
set(urdf_test_definitions "")

find_package(orocos_kdl QUIET)
# kdl_parser's package config is catkin-generated and find_package()s ROS's urdf, which pulls in
# pluginlib and ament_cmake; ament aborts the whole configuration when the python3 on PATH lacks the
# ament_package module (e.g. under pyenv). The library is plain, so find it directly instead.
find_path(VERESHCHAGIN_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
find_library(VERESHCHAGIN_KDL_PARSER_LIBRARY kdl_parser)
mark_as_advanced(VERESHCHAGIN_KDL_PARSER_INCLUDE_DIR VERESHCHAGIN_KDL_PARSER_LIBRARY)

if(orocos_kdl_FOUND AND VERESHCHAGIN_KDL_PARSER_INCLUDE_DIR AND VERESHCHAGIN_KDL_PARSER_LIBRARY)
  message(STATUS "URDF tests: KDL cross-check enabled (orocos_kdl ${orocos_kdl_VERSION}, ${VERESHCHAGIN_KDL_PARSER_LIBRARY})")
  list(APPEND urdf_test_sources kdl_crosscheck_test.cpp)
  list(APPEND urdf_test_libraries ${VERESHCHAGIN_KDL_PARSER_LIBRARY} ${orocos_kdl_LIBRARIES})
  list(APPEND urdf_test_definitions VERESHCHAGIN_HAVE_KDL=1)
  set(urdf_test_system_includes ${VERESHCHAGIN_KDL_PARSER_INCLUDE_DIR} ${orocos_kdl_INCLUDE_DIRS})
else()
  set(missing "")
  if(NOT orocos_kdl_FOUND)
    list(APPEND missing "orocos_kdl")
  endif()
  if(NOT VERESHCHAGIN_KDL_PARSER_INCLUDE_DIR OR NOT VERESHCHAGIN_KDL_PARSER_LIBRARY)
    list(APPEND missing "kdl_parser")
  endif()
  string(REPLACE ";" " and " missing "${missing}")
  message(STATUS "URDF tests: KDL cross-check skipped (${missing} not found)")
  list(APPEND urdf_test_sources kdl_missing_test.cpp)
  list(APPEND urdf_test_definitions "VERESHCHAGIN_KDL_MISSING=\"${missing} not found by CMake\"")
  set(urdf_test_system_includes "")
endif()

vereshchagin_add_test_executable(urdf_tests SOURCES ${urdf_test_sources} LIBRARIES ${urdf_test_libraries})
target_compile_definitions(urdf_tests PRIVATE ${urdf_test_definitions})
if(urdf_test_system_includes)
  target_include_directories(urdf_tests SYSTEM PRIVATE ${urdf_test_system_includes})
endif()
