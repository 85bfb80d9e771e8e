# Runs rtl_gen on a kernel it must reject and checks the exit code and the
# exact "file:line: error: sentence" form of the message (no IR dump, no
# crash). The output directory is a fresh one under SCRATCH, removed at the end.
string(RANDOM LENGTH 8 tag)
set(OUT "${SCRATCH}/rtl_gen_cli_error_${tag}")
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND ${RTL_GEN} --name bad --top bad_recursion --out ${OUT} ${SRC}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REMOVE_RECURSE "${OUT}")
if(rc EQUAL 0)
  message(FATAL_ERROR "rtl_gen accepted a recursive kernel")
endif()
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "rtl_gen exited with ${rc} (a crash?) instead of 1:\n${err}")
endif()
if(NOT err MATCHES "bad_recursion.cpp:2: error: recursion in depth is not synthesizable")
  message(FATAL_ERROR "unexpected message:\n${err}")
endif()
string(FIND "${err}" "define " ir_dump)
if(NOT ir_dump EQUAL -1)
  message(FATAL_ERROR "the message contains IR:\n${err}")
endif()
message(STATUS "rtl_gen: ${err}")
