# The URDF loader (include/vereshchagin/io/): robots/, robots/malformed/, inline documents and, where
# KDL is installed, the independent KDL cross-check of FK, RNEA, the mass matrix and ABA on the same
# files. Every test suite name starts with "urdf_" so that `ctest -R urdf` selects exactly these.

set(io_sources urdf_loader_test.cpp urdf_long_double_test.cpp)
set(io_definitions "")

# kdl_parser's package config is catkin-generated and find_package()s ROS's urdf, which pulls in
# pluginlib and ament_cmake; ament aborts the whole configuration when the python3 on PATH lacks the
# ament_package module (e.g. under pyenv). The library is plain, so find it directly instead.
find_path(VERESHCHAGIN_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
find_library(VERESHCHAGIN_KDL_PARSER_LIBRARY kdl_parser)
mark_as_advanced(VERESHCHAGIN_KDL_PARSER_INCLUDE_DIR VERESHCHAGIN_KDL_PARSER_LIBRARY)

if(VERESHCHAGIN_TEST_KDL AND VERESHCHAGIN_KDL_PARSER_INCLUDE_DIR AND VERESHCHAGIN_KDL_PARSER_LIBRARY)
  message(STATUS "URDF tests: KDL cross-check enabled (orocos_kdl ${orocos_kdl_VERSION}, ${VERESHCHAGIN_KDL_PARSER_LIBRARY})")
  list(APPEND io_sources kdl_crosscheck_test.cpp)
  set(with_kdl_parser ON)
else()
  if(VERESHCHAGIN_SANITIZE)
    set(missing "skipped in the sanitizer build (Debian's KDL is not instrumented)")
  elseif(NOT VERESHCHAGIN_TEST_KDL)
    set(missing "orocos_kdl not found by CMake")
  else()
    set(missing "kdl_parser not found by CMake")
  endif()
  message(STATUS "URDF tests: KDL cross-check skipped (${missing})")
  list(APPEND io_sources kdl_missing_test.cpp)
  list(APPEND io_definitions "VERESHCHAGIN_KDL_MISSING=\"${missing}\"")
  set(with_kdl_parser OFF)
endif()

vereshchagin_add_test_executable(io_tests KDL SOURCES ${io_sources})
target_compile_definitions(io_tests PRIVATE ${io_definitions})
if(with_kdl_parser)
  target_include_directories(io_tests SYSTEM PRIVATE ${VERESHCHAGIN_KDL_PARSER_INCLUDE_DIR})
  target_link_libraries(io_tests PRIVATE ${VERESHCHAGIN_KDL_PARSER_LIBRARY})
endif()
