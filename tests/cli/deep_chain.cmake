# A chain of LINKS links through the program with the default stack: `info` and `solve` must succeed
# and describe all of it (cmake -P).
#   -DMAKE_CHAIN=<generator> -DCLI=<program> -DLINKS=<n> -DWORK_DIR=<dir>

file(MAKE_DIRECTORY "${WORK_DIR}")
set(urdf "${WORK_DIR}/chain_${LINKS}.urdf")
set(task "${WORK_DIR}/chain_${LINKS}.json")

function(run what expect_substring)
  execute_process(COMMAND "${CLI}" ${ARGN} RESULT_VARIABLE rc OUTPUT_FILE "${WORK_DIR}/out.txt" ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what}: exit status ${rc}\n${err}")
  endif()
  file(SIZE "${WORK_DIR}/out.txt" size)
  file(READ "${WORK_DIR}/out.txt" head LIMIT 4096)
  file(READ "${WORK_DIR}/out.txt" tail OFFSET ${size}-4096)
  string(FIND "${head}${tail}" "${expect_substring}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what}: the output does not contain \"${expect_substring}\"")
  endif()
  message(STATUS "${what}: ok (${size} bytes)")
endfunction()

execute_process(COMMAND "${MAKE_CHAIN}" ${LINKS} "${urdf}" "${task}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "make_chain failed (${rc})")
endif()
run("info" "DoF          ${LINKS}" info "${urdf}")
run("solve" "\"rank_by_joint\": [" solve "${urdf}" "${task}")
