# The repository stands alone: no file names an absolute path of a developer's machine or a document
# outside the repository, and every relative Markdown link points at a file that exists.
find_program(VERESHCHAGIN_BASH bash)
if(VERESHCHAGIN_BASH)
  add_test(NAME repository.self_contained
           COMMAND ${VERESHCHAGIN_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/check_self_contained.sh ${PROJECT_SOURCE_DIR})
else()
  message(STATUS "repository.self_contained skipped: no bash")
endif()
if(VERESHCHAGIN_BASH)
  add_test(NAME repository.scripts_refuse_bad_input
           COMMAND ${VERESHCHAGIN_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/check_scripts.sh ${PROJECT_SOURCE_DIR})
endif()
