# Compiled parts: the optional precompiled instantiations (vereshchagin::precompiled), the URDF loader
# (component vereshchagin::urdf) and the command-line program.

if(VERESHCHAGIN_BUILD_PRECOMPILED OR VERESHCHAGIN_BUILD_TESTS OR VERESHCHAGIN_BUILD_CLI)
  add_library(vereshchagin_precompiled STATIC ${VERESHCHAGIN_PRECOMPILED_SOURCES})
  add_library(vereshchagin::precompiled ALIAS vereshchagin_precompiled)
  set_target_properties(vereshchagin_precompiled PROPERTIES EXPORT_NAME precompiled OUTPUT_NAME vereshchagin_precompiled
                        POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(vereshchagin_precompiled PUBLIC vereshchagin::vereshchagin)
  vereshchagin_target_warnings(vereshchagin_precompiled)
  install(TARGETS vereshchagin_precompiled EXPORT vereshchaginPrecompiledTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT vereshchaginPrecompiledTargets NAMESPACE vereshchagin:: DESTINATION ${VERESHCHAGIN_CMAKE_DIR})
endif()

if(VERESHCHAGIN_WITH_URDF)
  # urdfdom's package config also finds console_bridge and urdfdom_headers; its urdfdom_model target
  # brings TinyXML (urdfdom's public parser header includes tinyxml.h, and the loader reads the
  # document's element order with it).
  find_package(urdfdom REQUIRED)

  add_library(vereshchagin_urdf io/urdf.cpp)
  add_library(vereshchagin::urdf ALIAS vereshchagin_urdf)
  set_target_properties(vereshchagin_urdf PROPERTIES
    EXPORT_NAME urdf
    OUTPUT_NAME vereshchagin_urdf
    POSITION_INDEPENDENT_CODE ON)
  target_compile_features(vereshchagin_urdf PUBLIC cxx_std_17)
  # The public header includes only our own headers; urdfdom is an implementation detail (PRIVATE), and
  # imported targets' include directories are SYSTEM, so warnings in urdfdom/console_bridge headers
  # cannot fail our -Werror build.
  target_link_libraries(vereshchagin_urdf
    PUBLIC vereshchagin::vereshchagin
    PRIVATE urdfdom::urdfdom_model)
  vereshchagin_target_warnings(vereshchagin_urdf)

  install(TARGETS vereshchagin_urdf EXPORT vereshchaginUrdfTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT vereshchaginUrdfTargets NAMESPACE vereshchagin:: DESTINATION ${VERESHCHAGIN_CMAKE_DIR})
endif()

if(VERESHCHAGIN_BUILD_CLI)
  # The command-line program. `solve` and `info` need the URDF loader; `solve` reads and writes JSON
  # with nlohmann-json (the only code of the project that touches JSON). Without URDF support the
  # program keeps `demo` (then the spatial-algebra example), `spatial`, --help and --version.
  # The commands live in vereshchagin_cli_commands (the fuzzers link it too); main.cpp is the program.
  add_library(vereshchagin_cli_commands STATIC cli/demo.cpp)
  target_include_directories(vereshchagin_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
  # The solver and its report for double come precompiled (the CLI includes vereshchagin/precompiled.hpp).
  target_link_libraries(vereshchagin_cli_commands PUBLIC vereshchagin::vereshchagin vereshchagin::precompiled)
  if(TARGET vereshchagin::urdf)
    find_package(nlohmann_json 3 REQUIRED)
    target_sources(vereshchagin_cli_commands PRIVATE cli/robot.cpp cli/solve.cpp cli/task_io.cpp cli/text_report.cpp
                                                     cli/info.cpp)
    target_link_libraries(vereshchagin_cli_commands PUBLIC vereshchagin::urdf PRIVATE nlohmann_json::nlohmann_json)
    target_compile_definitions(vereshchagin_cli_commands PUBLIC VERESHCHAGIN_HAVE_URDF=1
      PRIVATE VERESHCHAGIN_SOURCE_ROBOTS="${PROJECT_SOURCE_DIR}/robots"
              VERESHCHAGIN_INSTALLED_ROBOTS="${CMAKE_INSTALL_FULL_DATADIR}/vereshchagin/robots")
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vereshchagin/robots)
  endif()
  vereshchagin_target_warnings(vereshchagin_cli_commands)

  add_executable(vereshchagin_cli cli/main.cpp)
  set_target_properties(vereshchagin_cli PROPERTIES OUTPUT_NAME vereshchagin)
  target_link_libraries(vereshchagin_cli PRIVATE vereshchagin_cli_commands)
  vereshchagin_target_warnings(vereshchagin_cli)
  install(TARGETS vereshchagin_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

  # `cmake --build --preset demo` builds and runs the demo (what the README's first command does).
  add_custom_target(run_demo COMMAND vereshchagin_cli demo
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} USES_TERMINAL
                    COMMENT "Running: vereshchagin demo")
endif()
