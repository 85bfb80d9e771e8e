# rtl_gen's pass options on passes/loop-pipelining/pipe.cpp, in a fresh
# scratch directory removed at the end:
#   --list-passes names every pass of the default pipeline;
#   --print-after=all prints a section after every pass of that pipeline,
#     the IR after IR passes and the passes' own dumps after the others;
#   --passes with a missing fact exits 2 naming the pass and the fact;
#   --passes / --print-after with an unknown name exit 2.
string(RANDOM LENGTH 8 tag)
set(dir "${SCRATCH}/rtl_gen_cli_passes_${tag}")
file(REMOVE_RECURSE "${dir}")
file(MAKE_DIRECTORY "${dir}")
set(errors "")

execute_process(COMMAND ${RTL_GEN} --list-passes RESULT_VARIABLE rc OUTPUT_VARIABLE list)
if(NOT rc EQUAL 0)
  string(APPEND errors "--list-passes exited ${rc}\n")
endif()
string(REGEX MATCH "default pipeline: ([^\n]*)" _ "${list}")
string(REPLACE "," ";" pipeline "${CMAKE_MATCH_1}")
list(LENGTH pipeline n)
if(n LESS 20)
  string(APPEND errors "--list-passes: a default pipeline of ${n} passes:\n${list}\n")
endif()

execute_process(COMMAND ${RTL_GEN} --name m --top pipe --out ${dir} -I${HLS_INCLUDE} --print-after=all ${SRC}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  string(APPEND errors "--print-after=all exited ${rc}: ${err}\n")
endif()
foreach(p ${pipeline})
  string(FIND "${out}" "; *** rtl_gen: after ${p} ***" at)
  if(at EQUAL -1)
    string(APPEND errors "--print-after=all printed nothing after ${p}\n")
  endif()
endforeach()
foreach(dump "cdfg: " "schedule: " "loop pipelines: 2" "qor: " "verilog: " "signature: " "memories: " "define ")
  string(FIND "${out}" "${dump}" at)
  if(at EQUAL -1)
    string(APPEND errors "--print-after=all: no '${dump}' in the output\n")
  endif()
endforeach()
if(NOT EXISTS "${dir}/m.v")
  string(APPEND errors "--print-after=all wrote no ${dir}/m.v\n")
endif()

execute_process(COMMAND ${RTL_GEN} --name m --top pipe --out ${dir} -I${HLS_INCLUDE} --passes=inlining-prep,cdfg ${SRC}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  string(APPEND errors "--passes=inlining-prep,cdfg exited ${rc}, not 2\n")
endif()
if(NOT err MATCHES "pass 'cdfg' requires 'memories', which no earlier pass established \\(run 'memory-lowering' before it\\)")
  string(APPEND errors "--passes=inlining-prep,cdfg: message '${err}'\n")
endif()

foreach(bad "--passes=inlining-prep,no-such-pass" "--print-after=no-such-pass")
  execute_process(COMMAND ${RTL_GEN} --name m --top pipe --out ${dir} ${bad} ${SRC}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "unknown pass 'no-such-pass'")
    string(APPEND errors "${bad}: exit ${rc}, message '${err}'\n")
  endif()
endforeach()

file(REMOVE_RECURSE "${dir}")
if(errors)
  message(FATAL_ERROR "${errors}")
endif()
message(STATUS "rtl_gen pass options: ${n} passes in the default pipeline, each printed")
