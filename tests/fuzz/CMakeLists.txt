# Fuzz targets for the two parsers users feed files to:
#   urdf_fuzz_target.cpp  the URDF loader, from a string
#   task_fuzz_target.cpp  a task file: parsed, solved on a chain and a tree, written in both formats
# In every test build, replay_main.cpp runs both over their seeds (robots/, tests/cli/tasks/) and the
# committed regressions (regressions/, where a crash the fuzzer finds is kept): ctest fuzz.replay_*.
# With VERESHCHAGIN_BUILD_FUZZERS=ON (the `fuzz` preset: clang, AddressSanitizer and UBSan) they are
# also libFuzzer programs, which run_fuzzers.sh runs.

if(NOT TARGET vereshchagin_cli_commands OR NOT TARGET vereshchagin::urdf)
  message(STATUS "Fuzz targets skipped: they need the URDF loader and the command-line program's commands")
  return()
endif()

set(seeds_urdf ${PROJECT_SOURCE_DIR}/robots ${PROJECT_SOURCE_DIR}/robots/malformed ${CMAKE_CURRENT_SOURCE_DIR}/regressions/urdf)
set(seeds_task ${PROJECT_SOURCE_DIR}/tests/cli/tasks ${PROJECT_SOURCE_DIR}/tests/cli/tasks/bad
               ${CMAKE_CURRENT_SOURCE_DIR}/regressions/task)

foreach(target urdf task)
  add_library(vereshchagin_fuzz_${target}_entry OBJECT ${target}_fuzz_target.cpp)
  target_link_libraries(vereshchagin_fuzz_${target}_entry PUBLIC vereshchagin_cli_commands)
  target_compile_definitions(vereshchagin_fuzz_${target}_entry PRIVATE VERESHCHAGIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  vereshchagin_target_warnings(vereshchagin_fuzz_${target}_entry)

  add_executable(vereshchagin_replay_${target} replay_main.cpp)
  target_link_libraries(vereshchagin_replay_${target} PRIVATE vereshchagin_fuzz_${target}_entry)
  vereshchagin_target_warnings(vereshchagin_replay_${target})
  if(VERESHCHAGIN_BUILD_TESTS)
    add_test(NAME fuzz.replay_${target} COMMAND vereshchagin_replay_${target} ${seeds_${target}})
  endif()

  if(VERESHCHAGIN_BUILD_FUZZERS)
    add_executable(vereshchagin_fuzz_${target})
    target_link_libraries(vereshchagin_fuzz_${target} PRIVATE vereshchagin_fuzz_${target}_entry)
    target_link_options(vereshchagin_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
