# Compiled parts: the command-line program (and, from the model issue on, the URDF loader).

if(VERESHCHAGIN_BUILD_CLI)
  add_executable(vereshchagin_cli cli/main.cpp)
  set_target_properties(vereshchagin_cli PROPERTIES OUTPUT_NAME vereshchagin)
  target_link_libraries(vereshchagin_cli PRIVATE vereshchagin::vereshchagin)
  vereshchagin_target_warnings(vereshchagin_cli)
  install(TARGETS vereshchagin_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

  # `cmake --build --preset demo` builds and runs the demo (what the README's first command does).
  add_custom_target(run_demo COMMAND vereshchagin_cli demo
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} USES_TERMINAL
                    COMMENT "Running: vereshchagin demo")
endif()
