# rtl_gen on hostile command lines and kernels (issue 25): each case has an
# expected exit status and a pattern its stderr must match; no case may crash
# (an exit status other than 0, 1 or 2), take longer than 60 s, or write
# outside its --out directory. Kernels that compile are linted by Verilator
# when it is installed. Runs in a fresh scratch directory removed at the end.
#   -DRTL_GEN=<rtl_gen> -DDIR=<hostile/ sources> -DSCRATCH=<dir> [-DVERILATOR=<verilator>]
string(RANDOM LENGTH 8 tag)
set(root "${SCRATCH}/rtl_gen_cli_hostile_${tag}")
file(REMOVE_RECURSE "${root}")
file(MAKE_DIRECTORY "${root}/cwd")
set(errors "")
set(count 0)

# check(<case> <expected status> <stderr regex> <rtl_gen args>...): --out is
# ${root}/<case>/out, and nothing may appear in ${root}/<case> beside it.
function(check name status pattern)
  set(out "${root}/${name}/out")
  file(MAKE_DIRECTORY "${root}/${name}")
  execute_process(COMMAND ${RTL_GEN} --out ${out} ${ARGN}
    WORKING_DIRECTORY "${root}/cwd" TIMEOUT 60
    RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  math(EXPR n "${count} + 1")
  set(count ${n} PARENT_SCOPE)
  if(NOT "${rc}" STREQUAL "${status}")
    string(APPEND errors "${name}: exit '${rc}', expected ${status}:\n${stderr}\n")
  elseif(NOT stderr MATCHES "${pattern}")
    string(APPEND errors "${name}: stderr does not match '${pattern}':\n${stderr}\n")
  endif()
  file(GLOB stray LIST_DIRECTORIES true "${root}/${name}/*" "${root}/cwd/*" "${root}/*.v")
  list(REMOVE_ITEM stray "${out}")
  if(stray)
    string(APPEND errors "${name}: files written outside --out: ${stray}\n")
  endif()
  if(status EQUAL 0 AND VERILATOR)
    file(GLOB flist "${out}/*.f")
    execute_process(COMMAND ${VERILATOR} --lint-only -Wall -f ${flist}
      RESULT_VARIABLE lrc ERROR_VARIABLE lint)
    if(NOT lrc EQUAL 0)
      string(APPEND errors "${name}: the Verilog is not lint-clean:\n${lint}\n")
    endif()
  endif()
  set(errors "${errors}" PARENT_SCOPE)
endfunction()

set(K --name m --top k)
# Tops that are not external functions: compiled (the top made external).
check(static_top 0 "" ${K} ${DIR}/static_top.cpp)
check(anon_top 0 "" ${K} ${DIR}/anon_top.cpp)
check(inline_top 0 "" ${K} ${DIR}/inline_top.cpp)
check(template_top 0 "" ${K} ${DIR}/template_top.cpp)
check(uncalled_static_top 1 "the top function 'k' is not defined in the kernel sources \\(a static or inline function that nothing calls"
  ${K} ${DIR}/uncalled_static_top.cpp)
# Memory bound: at the declaration, within the time limit; configurable.
check(big_global 1 "big_global.cpp:2: error: 'buf' holds 32000000000 bits, more than the limit of 268435456 bits"
  ${K} ${DIR}/big_global.cpp)
check(big_local 1 "big_local.cpp:3: error: 'buf' holds 32000000000 bits, more than the limit of 268435456 bits"
  ${K} ${DIR}/big_local.cpp)
check(small_bound 1 "big_local.cpp:3: error: 'buf' holds 32000000000 bits, more than the limit of 32 bits"
  --max-memory-bits 32 ${K} ${DIR}/big_local.cpp)
check(bad_bound 2 "--max-memory-bits wants a positive whole number, got '-5'"
  --max-memory-bits -5 ${K} ${DIR}/plain.cpp)
# Constructs with a clear error at the kernel's own line.
check(atomic_top 1 "atomic_top.cpp:5: error: atomic operations \\(std::atomic" ${K} ${DIR}/atomic_top.cpp)
check(static_local 1 "static_local.cpp:4: error: a static local variable of k with a run-time initializer"
  ${K} ${DIR}/static_local.cpp)
# exit() is the end of the call (exit_kind / exit_status), but not from a sub-module.
check(exit_top 0 "" ${K} ${DIR}/exit_top.c)
check(exit_sub 1 "exit_sub.c:8: error: the call to check may end the kernel on exit\\(\\) or abort\\(\\), which a NAVION_NO_INLINE function cannot do"
  ${K} ${DIR}/exit_sub.c)
check(div_zero 1 "div_zero.cpp:2:[0-9]+: error: division by zero" ${K} ${DIR}/div_zero.cpp)
check(two_definitions 1 "plain_again.cpp: error: 'k\\(int, int\\)' is defined both here and in .*plain.cpp"
  ${K} ${DIR}/plain.cpp ${DIR}/plain_again.cpp)
# Not a C/C++ source.
check(text_file 1 "notes.txt: error: not a C or C\\+\\+ source file" ${K} ${DIR}/notes.txt)
check(directory 1 "hostile: error: is a directory, not a C or C\\+\\+ source file" ${K} ${DIR})
check(executable 1 "error: not a C or C\\+\\+ source file" ${K} ${CMAKE_COMMAND})
check(missing 1 "nothing.cpp: error: the kernel source does not exist" ${K} ${DIR}/nothing.cpp)
# The command line.
check(no_top 2 "error: --top FUNCTION \\(the top function\\) is required" --name m ${DIR}/plain.cpp)
check(no_name 2 "error: --name NAME \\(the module name\\) is required" --top k ${DIR}/plain.cpp)
check(no_source 2 "error: a kernel SOURCE is required" ${K})
foreach(clock nan inf -inf 1e-300 1e300 0 -1 10x)
  check(clock_${clock} 2 "--clock-ns wants a period from 0.05 to 1e\\+06 ns, got '${clock}'"
    --clock-ns ${clock} ${K} ${DIR}/plain.cpp)
endforeach()
# --option=value is the same as --option value.
check(clock_eq 2 "--clock-ns wants a period from 0.05 to 1e\\+06 ns, got 'nan'"
  --clock-ns=nan ${K} ${DIR}/plain.cpp)
check(name_eq 0 "" --name=m --top=k --max-memory-bits=4096 ${DIR}/plain.cpp)
check(name_eq_empty 2 "--name NAME \\(the module name\\) is required" --name= --top k ${DIR}/plain.cpp)
set(i 0)
foreach(name "module" "a-b c" "../../escaped" "/tmp/abs" "9lives" "x__y" "trailing_")
  math(EXPR i "${i} + 1")
  check(name_${i} 2 "--name '.*' is not a usable module name: it must be a Verilog identifier"
    --name "${name}" --top k ${DIR}/plain.cpp)
endforeach()
file(GLOB escaped "${SCRATCH}/escaped*" "${root}/escaped*")
if(escaped)
  string(APPEND errors "--name ../../escaped wrote ${escaped}\n")
endif()
check(good_name 0 "" --name Kernel_2 --top k ${DIR}/plain.cpp)

file(REMOVE_RECURSE "${root}")
if(errors)
  message(FATAL_ERROR "${errors}")
endif()
message(STATUS "rtl_gen: ${count} hostile cases, each with the expected status and message")
