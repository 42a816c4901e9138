# Warnings for our own compiled targets (tests, CLI, URDF loader), never put on the INTERFACE target,
# so users choose their own flags.
function(vereshchagin_target_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
    if(VERESHCHAGIN_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  elseif(MSVC)
    target_compile_options(${target} PRIVATE /W4 $<$<BOOL:${VERESHCHAGIN_WARNINGS_AS_ERRORS}>:/WX>)
  endif()
endfunction()
