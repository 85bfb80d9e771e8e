# rtl_gen tests: unit tests of the stages (label unit), co-simulation of the
# coverage kernels against their native builds (label cosim).
set(K ${CMAKE_CURRENT_SOURCE_DIR}/kernels)

# Golden Verilog (label unit) and the explicit target that regenerates it.
navion_add_gtest(NAME rtl_gen_golden_test SOURCES golden_test.cpp LIBS rtl_gen_core rtl_gen_test_support LABELS unit)
target_compile_definitions(rtl_gen_golden_test PRIVATE RTL_GEN_KERNELS_DIR="${K}"
  RTL_GEN_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
add_custom_target(rtl_gen_update_golden
  COMMAND ${CMAKE_COMMAND} -E env RTL_GEN_UPDATE_GOLDEN=1 $<TARGET_FILE:rtl_gen_golden_test>
  DEPENDS rtl_gen_golden_test
  COMMENT "Regenerating rtl_gen/tests/golden/*.v"
  VERBATIM)

# One test per registered pass (label unit): passes/<pass>/pass_test.cpp runs
# that pass alone through the registry on the input files next to it;
# rtl_gen_pass_registry_test requires such a directory for every pass.
set(RTL_GEN_PASS_DEFS RTL_GEN_PASS_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}/passes"
  RTL_GEN_HLS_INCLUDE="${PROJECT_SOURCE_DIR}/hls/common/include")
file(GLOB RTL_GEN_PASS_TESTS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/passes CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/passes/*/pass_test.cpp)
foreach(t ${RTL_GEN_PASS_TESTS})
  get_filename_component(pass ${t} DIRECTORY)
  string(REPLACE "-" "_" id ${pass})
  navion_add_gtest(NAME rtl_gen_pass_${id}_test SOURCES passes/${t} LIBS rtl_gen_core rtl_gen_test_support LABELS unit)
  target_compile_definitions(rtl_gen_pass_${id}_test PRIVATE ${RTL_GEN_PASS_DEFS})
endforeach()
navion_add_gtest(NAME rtl_gen_pass_registry_test SOURCES passes/registry_test.cpp LIBS rtl_gen_core LABELS unit)
target_compile_definitions(rtl_gen_pass_registry_test PRIVATE ${RTL_GEN_PASS_DEFS})
target_compile_definitions(rtl_gen_dead_bit_uses_test PRIVATE ${RTL_GEN_PASS_DEFS})
target_compile_definitions(rtl_gen_cdfg_test PRIVATE ${RTL_GEN_PASS_DEFS})

# The command line tool: a rejected construct gives file:line: error: and
# exit status 1 (the message checked by errors/expect_error.cmake); the pass
# options by cli/pass_options.cmake. Each writes into a fresh directory under
# the build's scratch directory and removes it.
set(RTL_GEN_SCRATCH ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${RTL_GEN_SCRATCH})
# rtl_gen's command line fuzzed from outside the process (label unit).
add_subdirectory(fuzz)
add_test(NAME rtl_gen_cli_rejects_recursion
  COMMAND rtl_gen --name bad --top bad_recursion --out ${RTL_GEN_SCRATCH}/never_written ${CMAKE_CURRENT_SOURCE_DIR}/errors/bad_recursion.cpp)
set_tests_properties(rtl_gen_cli_rejects_recursion PROPERTIES LABELS unit WILL_FAIL ON)
add_test(NAME rtl_gen_cli_recursion_message
  COMMAND ${CMAKE_COMMAND} -DRTL_GEN=$<TARGET_FILE:rtl_gen> -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/errors/bad_recursion.cpp
          -DSCRATCH=${RTL_GEN_SCRATCH} -P ${CMAKE_CURRENT_SOURCE_DIR}/errors/expect_error.cmake)
set_tests_properties(rtl_gen_cli_recursion_message PROPERTIES LABELS unit)
add_test(NAME rtl_gen_cli_pass_options
  COMMAND ${CMAKE_COMMAND} -DRTL_GEN=$<TARGET_FILE:rtl_gen> -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/passes/loop-pipelining/pipe.cpp
          -DHLS_INCLUDE=${PROJECT_SOURCE_DIR}/hls/common/include -DSCRATCH=${RTL_GEN_SCRATCH}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/pass_options.cmake)
set_tests_properties(rtl_gen_cli_pass_options PROPERTIES LABELS unit)
find_program(RTL_GEN_VERILATOR verilator)
add_test(NAME rtl_gen_cli_hostile_inputs
  COMMAND ${CMAKE_COMMAND} -DRTL_GEN=$<TARGET_FILE:rtl_gen> -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile
          -DSCRATCH=${RTL_GEN_SCRATCH} -DVERILATOR=${RTL_GEN_VERILATOR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile_inputs.cmake)
set_tests_properties(rtl_gen_cli_hostile_inputs PROPERTIES LABELS unit TIMEOUT 600)

# navion_rtl_cosim_group(<test> KERNELS <k>... [INCLUDES ..] [LIBS ..])
# Every kernel k is rtl_gen/tests/kernels/k.cpp with top function k; one
# GoogleTest binary cosim/<test>.cpp checks several kernels, so the Verilator
# runtime and the test harness are built once per group.
function(navion_rtl_cosim_group test)
  cmake_parse_arguments(G "" "" "KERNELS;LIBS" ${ARGN})
  set(libs)
  foreach(k ${G_KERNELS})
    navion_add_hls_kernel(NAME ${k} TOP ${k} SOURCES ${K}/${k}.cpp INCLUDES ${K} LIBS ${G_LIBS})
    if(NOT ${k}_RTL_AVAILABLE)
      return()
    endif()
    list(APPEND libs ${k}_csim ${k}_rtl)
    get_target_property(flist ${k}_rtl NAVION_RTL_FILELIST)
    add_test(NAME rtl_gen_verilog_${k} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_verilog.sh ${flist} ${k})
    set_tests_properties(rtl_gen_verilog_${k} PROPERTIES LABELS cosim TIMEOUT 300)
  endforeach()
  navion_add_gtest(NAME rtl_gen_${test} SOURCES cosim/${test}.cpp LIBS ${libs} LABELS cosim)
endfunction()

navion_rtl_cosim_group(cosim_arith_test KERNELS
  arith_mix div_rem bitint_widths int64_mac minmax_bits narrow_signed bool_logic fixed_point fixed_bits
  LIBS navion_hls_common)
navion_rtl_cosim_group(cosim_control_test KERNELS
  if_else switch_case nested_loops early_exit inlined_calls sort_search sat_clamp)
navion_rtl_cosim_group(cosim_memory_test KERNELS
  struct_array pointer_walk global_rom global_state local_arrays mem_copy unroll_pragma mini_cipher adpcm_codec)

# Accesses through a choice of arrays: one of two arrays, a pointer walk's
# exit value, a static pointer variable (memory_lowering.h, pointer_select.h,
# pointer_globals.h).
navion_rtl_cosim_group(cosim_pointer_choice_test KERNELS two_array_read pointer_walk_exit read_cursor)

# exit(status), _Exit, quick_exit and abort() as the end of the kernel (a C
# kernel and a C++ one): navion::kernel_exit from both builds.
navion_add_hls_kernel(NAME exit_scan TOP exit_scan SOURCES ${K}/exit_scan.c INCLUDES ${K})
navion_add_hls_kernel(NAME exit_search TOP exit_search SOURCES ${K}/exit_search.cpp INCLUDES ${K}
  LIBS navion_hls_common)
if(exit_scan_RTL_AVAILABLE AND exit_search_RTL_AVAILABLE)
  foreach(k exit_scan exit_search)
    get_target_property(flist ${k}_rtl NAVION_RTL_FILELIST)
    add_test(NAME rtl_gen_verilog_${k} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_verilog.sh ${flist} ${k})
    set_tests_properties(rtl_gen_verilog_${k} PROPERTIES LABELS cosim TIMEOUT 300)
  endforeach()
  navion_add_gtest(NAME rtl_gen_cosim_kernel_exit_test SOURCES cosim/cosim_kernel_exit_test.cpp
    LIBS exit_scan_csim exit_scan_rtl exit_search_csim exit_search_rtl LABELS cosim)
endif()

# Division and remainder by constants as multiply-high (div_by_constant.h).
navion_rtl_cosim_group(cosim_div_const_test KERNELS div_const)

navion_rtl_cosim_group(cosim_regress_test KERNELS mixed_struct wide_bitint mem_move struct_copy struct_param LIBS navion_hls_common)

# A global struct of arrays split into one memory per field, its fields
# (and whole nested structs, field by field) handed to sub-modules
# (global_struct_split.h).
navion_rtl_cosim_group(cosim_global_struct_test KERNELS gs_state gs_handoff gs_window gs_config LIBS navion_hls_common)

# Sub-module instances on gated clocks (rtl_gen --clock-gate): the same
# kernel body built with and without the gates, the same bits and cycles.
navion_add_hls_kernel(NAME cg_plain TOP cg_plain SOURCES ${K}/cg_plain.cpp INCLUDES ${K}
  LIBS navion_hls_common)
navion_add_hls_kernel(NAME cg_gated TOP cg_gated SOURCES ${K}/cg_gated.cpp INCLUDES ${K}
  LIBS navion_hls_common RTL_GEN_ARGS --clock-gate)
if(cg_plain_RTL_AVAILABLE AND cg_gated_RTL_AVAILABLE)
  foreach(k cg_plain cg_gated)
    get_target_property(flist ${k}_rtl NAVION_RTL_FILELIST)
    add_test(NAME rtl_gen_verilog_${k} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_verilog.sh ${flist} ${k})
    set_tests_properties(rtl_gen_verilog_${k} PROPERTIES LABELS cosim TIMEOUT 300)
  endforeach()
  navion_add_gtest(NAME rtl_gen_cosim_clock_gate_test SOURCES cosim/cosim_clock_gate_test.cpp
    LIBS cg_plain_csim cg_plain_rtl cg_gated_csim cg_gated_rtl LABELS cosim)
  target_compile_definitions(rtl_gen_cosim_clock_gate_test PRIVATE
    CG_GATED_V="$<TARGET_PROPERTY:cg_gated_rtl,NAVION_RTL_VERILOG>"
    CG_PLAIN_V="$<TARGET_PROPERTY:cg_plain_rtl,NAVION_RTL_VERILOG>")
endif()

# Dataflow regions, stream parameters and the deadlock report.
navion_rtl_cosim_group(cosim_dataflow_test KERNELS
  df_pair df_chain df_fork_join df_buffer df_deadlock df_stream_sum df_nested df_sub_calls df_sub_arrays df_sub_lanes
  LIBS navion_hls_common)
if(TARGET rtl_gen_cosim_dataflow_test)
  # The sub-module tests count the instances in the generated Verilog.
  target_compile_definitions(rtl_gen_cosim_dataflow_test PRIVATE
    DF_SUB_CALLS_V="$<TARGET_PROPERTY:df_sub_calls_rtl,NAVION_RTL_VERILOG>"
    DF_SUB_ARRAYS_V="$<TARGET_PROPERTY:df_sub_arrays_rtl,NAVION_RTL_VERILOG>")
endif()

# Double precision through the binary64 library (rtl_gen/lib/fp64).
navion_rtl_cosim_group(cosim_fp64_test KERNELS fp_matvec fp_newton fp_compare fp_convert fp_imu fp_accum fp_reduce)

# FST tracing on demand: a kernel built with TRACE writes a waveform.
navion_add_hls_kernel(NAME if_else_traced TOP if_else SOURCES ${K}/if_else.cpp INCLUDES ${K} TRACE)
if(if_else_traced_RTL_AVAILABLE)
  navion_add_gtest(NAME rtl_gen_cosim_trace_test SOURCES cosim/cosim_trace_test.cpp
    LIBS if_else_traced_csim if_else_traced_rtl rtl_gen_test_support LABELS cosim)
endif()

# navion_rtl_stats_group(<test> KERNELS <k>... [LIBS <lib>...]): the kernels
# built by rtl_gen, each checked by lint + Yosys (rtl_gen_verilog_<k>), and
# the GoogleTest binary cosim/<test>.cpp linked with their C-sim and RTL
# libraries (and LIBS), each kernel's report (<k>.qor.json) path passed as <K>_STATS.
function(navion_rtl_stats_group test)
  cmake_parse_arguments(G "" "" "KERNELS;LIBS" ${ARGN})
  set(libs ${G_LIBS})
  set(defs)
  foreach(k ${G_KERNELS})
    navion_add_hls_kernel(NAME ${k} TOP ${k} SOURCES ${K}/${k}.cpp INCLUDES ${K} LIBS navion_hls_common)
    if(NOT ${k}_RTL_AVAILABLE)
      return()
    endif()
    list(APPEND libs ${k}_csim ${k}_rtl)
    get_target_property(v ${k}_rtl NAVION_RTL_VERILOG)
    string(REPLACE ".v" ".qor.json" stats ${v})
    string(TOUPPER ${k} KU)
    list(APPEND defs ${KU}_STATS="${stats}")
    get_target_property(flist ${k}_rtl NAVION_RTL_FILELIST)
    add_test(NAME rtl_gen_verilog_${k} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_verilog.sh ${flist} ${k})
    set_tests_properties(rtl_gen_verilog_${k} PROPERTIES LABELS cosim TIMEOUT 300)
  endforeach()
  find_package(nlohmann_json REQUIRED)
  navion_add_gtest(NAME rtl_gen_${test} SOURCES cosim/${test}.cpp LIBS ${libs} nlohmann_json::nlohmann_json LABELS cosim)
  target_compile_definitions(rtl_gen_${test} PRIVATE ${defs})
endfunction()

# navion_rtl_variant(<k> <suffix> [LIBS_VAR <var>] [DEFS_VAR <var>] [CSIM] [CHECK]
#                    [PIPELINE_OFF] [RTL_GEN_ARGS <args>...])
# Kernel k's source with its function renamed <k>_<suffix> (and, with
# PIPELINE_OFF, NAVION_PIPELINE(1) replaced by NAVION_PIPELINE_OFF), built by
# rtl_gen with RTL_GEN_ARGS. Appends <k>_<suffix>_rtl (and its _csim with CSIM)
# to LIBS_VAR and <K>_<SUFFIX>_STATS="..." <K>_<SUFFIX>_VERILOG="..." to
# DEFS_VAR; CHECK adds the lint + Yosys test rtl_gen_verilog_<k>_<suffix>.
# Sets <k>_<suffix>_RTL_AVAILABLE in the caller's scope.
function(navion_rtl_variant k sfx)
  cmake_parse_arguments(V "CSIM;CHECK;PIPELINE_OFF" "LIBS_VAR;DEFS_VAR" "RTL_GEN_ARGS" ${ARGN})
  set(n ${k}_${sfx})
  file(READ ${K}/${k}.cpp src)
  if(V_PIPELINE_OFF)
    string(REPLACE "NAVION_PIPELINE(1)" "NAVION_PIPELINE_OFF" src "${src}")
  endif()
  string(REPLACE " ${k}(" " ${n}(" src "${src}")
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${sfx}_kernels/${n}.cpp)
  file(CONFIGURE OUTPUT ${out} CONTENT "${src}" @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${K}/${k}.cpp)
  navion_add_hls_kernel(NAME ${n} TOP ${n} SOURCES ${out} INCLUDES ${K} LIBS navion_hls_common RTL_GEN_ARGS ${V_RTL_GEN_ARGS})
  set(${n}_RTL_AVAILABLE ${${n}_RTL_AVAILABLE} PARENT_SCOPE)
  if(NOT ${n}_RTL_AVAILABLE)
    return()
  endif()
  if(V_LIBS_VAR)
    set(libs ${${V_LIBS_VAR}} ${n}_rtl)
    if(V_CSIM)
      list(APPEND libs ${n}_csim)
    endif()
    set(${V_LIBS_VAR} ${libs} PARENT_SCOPE)
  endif()
  get_target_property(v ${n}_rtl NAVION_RTL_VERILOG)
  if(V_DEFS_VAR)
    string(REPLACE ".v" ".qor.json" stats ${v})
    string(TOUPPER ${n} NU)
    set(${V_DEFS_VAR} ${${V_DEFS_VAR}} ${NU}_STATS="${stats}" ${NU}_VERILOG="${v}" PARENT_SCOPE)
  endif()
  if(V_CHECK)
    get_target_property(flist ${n}_rtl NAVION_RTL_FILELIST)
    add_test(NAME rtl_gen_verilog_${n} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_verilog.sh ${flist} ${n})
    set_tests_properties(rtl_gen_verilog_${n} PROPERTIES LABELS cosim TIMEOUT 300)
  endif()
endfunction()

# Pipelined loops (modulo scheduling): each kernel bit-exact against its
# native build, its achieved II and its cycle count checked against the
# figures in its stats.json.
navion_rtl_stats_group(cosim_pipeline_test KERNELS pipe_accumulate pipe_mul_recurrence pipe_histogram
  pipe_early_exit pipe_mac pipe_unroll pipe_nested pipe_partition div_pow2 pipe_fp_share)

# Loop flattening (NAVION_FLATTEN): flattened nests pipelined across rows,
# bit-exact against their native builds, cycles against stats.json figures;
# nests that are not perfect left as they are, with the reason.
navion_rtl_stats_group(cosim_flatten_test KERNELS flat_transpose flat_transpose_nested flat_box flat_next_row flat_rejects)

# Partitioned array parameters: one port per bank, served by the wrapper from
# the caller's one array; II with and without the directives.
navion_rtl_stats_group(cosim_param_partition_test KERNELS part_param part_param_plain)

# Multiplies by constants as shifts and adds: bit-exact against native.
navion_rtl_stats_group(cosim_const_mul_test KERNELS const_mul)

# Pipelined loops with several exits (break, return) and select-only
# recurrences: bit-exact against native, II from stats.json, cycles against
# the same kernels with pipelining switched off (<k>_seq: the source with
# NAVION_PIPELINE(1) replaced by NAVION_PIPELINE_OFF and the function renamed).
set(PIPE_EXIT_KERNELS pipe_search pipe_two_exits pipe_return pipe_argmin pipe_argmin_packed)
set(pipe_exit_seq)
foreach(k ${PIPE_EXIT_KERNELS})
  navion_rtl_variant(${k} seq PIPELINE_OFF LIBS_VAR pipe_exit_seq)
endforeach()
navion_rtl_stats_group(cosim_pipe_exit_test KERNELS ${PIPE_EXIT_KERNELS} LIBS ${pipe_exit_seq})

# Binary64 units: limits (--fp64-units, unit_limits.h) and iterative units
# in a pipelined loop (pipe_fp_div). Each kernel also built as <k>_lim (the
# function renamed) with add=1,mul=2,div=1,sqrt=1; both bit-exact against
# native, units counted in the Verilog, II and cycles from stats.json.
set(UNIT_LIMIT_KERNELS fp_limit pipe_fp_limit pipe_fp_div)
set(unit_limit_libs)
set(unit_limit_defs)
foreach(k ${UNIT_LIMIT_KERNELS})
  navion_rtl_variant(${k} lim LIBS_VAR unit_limit_libs DEFS_VAR unit_limit_defs
    RTL_GEN_ARGS --fp64-units add=1,mul=2,div=1,sqrt=1)
endforeach()
# pipe_fp_div also as pipe_fp_div_cp with --fp64-copies 3: its divider and
# root in three copies each, started in turn (II 30 -> 10).
navion_rtl_variant(pipe_fp_div cp CHECK LIBS_VAR unit_limit_libs DEFS_VAR unit_limit_defs RTL_GEN_ARGS --fp64-copies 3)
navion_rtl_stats_group(cosim_unit_limits_test KERNELS ${UNIT_LIMIT_KERNELS} LIBS ${unit_limit_libs})
if(TARGET rtl_gen_cosim_unit_limits_test)
  target_compile_definitions(rtl_gen_cosim_unit_limits_test PRIVATE ${unit_limit_defs})
endif()

# Register sharing (the default): share_regs and share_regs_cfg also built as
# <k>_ns (the function renamed) with --no-share-registers; all bit-exact
# against native, the same cycles, fewer register bits shared.
set(share_ns_libs)
set(share_ns_defs)
foreach(k share_regs share_regs_cfg)
  navion_rtl_variant(${k} ns CHECK LIBS_VAR share_ns_libs DEFS_VAR share_ns_defs RTL_GEN_ARGS --no-share-registers)
endforeach()
if(share_regs_ns_RTL_AVAILABLE AND share_regs_cfg_ns_RTL_AVAILABLE)
  navion_rtl_stats_group(cosim_share_regs_test KERNELS share_regs share_regs_cfg LIBS ${share_ns_libs})
  if(TARGET rtl_gen_cosim_share_regs_test)
    foreach(k share_regs share_regs_cfg)
      get_target_property(sv ${k}_rtl NAVION_RTL_VERILOG)
      string(TOUPPER ${k} KU)
      list(APPEND share_ns_defs ${KU}_VERILOG="${sv}")
    endforeach()
    target_compile_definitions(rtl_gen_cosim_share_regs_test PRIVATE ${share_ns_defs})
  endif()
endif()

# Local RAM sharing (the default): share_mem also built as share_mem_nm with
# --no-share-memories; both bit-exact against native, the same cycles, the
# memory bits of the shared build those of its pools.
set(share_nm_libs)
set(share_nm_defs)
navion_rtl_variant(share_mem nm CHECK LIBS_VAR share_nm_libs DEFS_VAR share_nm_defs RTL_GEN_ARGS --no-share-memories)
if(share_mem_nm_RTL_AVAILABLE)
  navion_rtl_stats_group(cosim_share_mem_test KERNELS share_mem LIBS ${share_nm_libs})
  if(TARGET rtl_gen_cosim_share_mem_test)
    get_target_property(sv share_mem_rtl NAVION_RTL_VERILOG)
    target_compile_definitions(rtl_gen_cosim_share_mem_test PRIVATE ${share_nm_defs} SHARE_MEM_VERILOG="${sv}")
  endif()
endif()

# Dual-port memory ports (--dual-port): each kernel also built as <k>_dp (the
# function renamed) with its read-and-written parameter as a read port and a
# write port; both bit-exact against native, II 2 against II 1.
set(DUAL_PORT_KERNELS dual_axpy dual_bins)
set(dual_port_libs)
set(dual_port_defs)
set(dual_port_names dual_axpy:y dual_bins:bins)
foreach(kp ${dual_port_names})
  string(REPLACE ":" ";" kp ${kp})
  list(GET kp 0 k)
  list(GET kp 1 port)
  navion_rtl_variant(${k} dp CSIM CHECK LIBS_VAR dual_port_libs DEFS_VAR dual_port_defs RTL_GEN_ARGS --dual-port ${port})
endforeach()
navion_rtl_stats_group(cosim_dual_port_test KERNELS ${DUAL_PORT_KERNELS} LIBS ${dual_port_libs})
if(TARGET rtl_gen_cosim_dual_port_test)
  target_compile_definitions(rtl_gen_cosim_dual_port_test PRIVATE ${dual_port_defs})
endif()

# The generality suite (generality/): self-checking programs of the kinds HLS
# tools are judged by, in C and C++, each built by rtl_gen as gen_<program>
# and co-simulated bit-exactly against its native build and an independent
# reference; the test also writes the suite's table (cycles, states,
# register and memory bits, rtl_gen time) when NAVION_GENERALITY_TABLE names
# a file (rtl_gen_update_generality_table puts it into docs/rtl_gen.md).
set(GEN ${CMAKE_CURRENT_SOURCE_DIR}/generality)
set(GENERALITY_PROGRAMS sha256.c aes128.c crc.c g711.c sieve.c
  softfloat.cpp risc.cpp huffman.cpp ntt.cpp rsa.cpp)
set(gen_libs)
set(gen_defs)
set(gen_available ON)
foreach(f ${GENERALITY_PROGRAMS})
  get_filename_component(p ${f} NAME_WE)
  set(clang_args)
  if(p STREQUAL "risc")
    set(clang_args CLANG_ARGS -DRISC_MAX_STEPS=4096)  # both builds need it
  endif()
  navion_add_hls_kernel(NAME gen_${p} TOP ${p} SOURCES ${GEN}/${f} INCLUDES ${GEN} ${clang_args})
  if(NOT gen_${p}_RTL_AVAILABLE)
    set(gen_available OFF)
    break()
  endif()
  list(APPEND gen_libs gen_${p}_csim gen_${p}_rtl)
  get_target_property(v gen_${p}_rtl NAVION_RTL_VERILOG)
  string(REPLACE ".v" ".qor.json" stats ${v})
  string(TOUPPER ${p} PU)
  list(APPEND gen_defs GEN_${PU}_STATS="${stats}")
endforeach()
if(gen_available)
  find_package(nlohmann_json REQUIRED)
  navion_add_gtest(NAME rtl_gen_cosim_generality_test SOURCES cosim/cosim_generality_test.cpp
    LIBS ${gen_libs} nlohmann_json::nlohmann_json LABELS cosim)
  target_compile_definitions(rtl_gen_cosim_generality_test PRIVATE ${gen_defs})
  # The NTT with functions of 40+ IR instructions called from several sites
  # kept as sub-modules (powmod), against the inlined build's report.
  navion_add_hls_kernel(NAME gen_ntt_kept TOP ntt SOURCES ${GEN}/ntt.cpp INCLUDES ${GEN}
    RTL_GEN_ARGS --no-inline-min-size=40)
  if(gen_ntt_kept_RTL_AVAILABLE)
    get_target_property(v gen_ntt_kept_rtl NAVION_RTL_VERILOG)
    string(REPLACE ".v" ".qor.json" kept_stats ${v})
    navion_add_gtest(NAME rtl_gen_cosim_shared_functions_test SOURCES cosim/cosim_shared_functions_test.cpp
      LIBS gen_ntt_kept_csim gen_ntt_kept_rtl nlohmann_json::nlohmann_json LABELS cosim)
    target_compile_definitions(rtl_gen_cosim_shared_functions_test PRIVATE
      GEN_NTT_KEPT_STATS="${kept_stats}" GEN_NTT_KEPT_V="${v}" ${gen_defs})
  endif()
  add_custom_target(rtl_gen_update_generality_table
    COMMAND ${CMAKE_COMMAND} -E env NAVION_GENERALITY_TABLE=${CMAKE_CURRENT_BINARY_DIR}/generality_table.md
            $<TARGET_FILE:rtl_gen_cosim_generality_test>
    COMMAND ${CMAKE_COMMAND} -DTABLE=${CMAKE_CURRENT_BINARY_DIR}/generality_table.md
            -DDOC=${PROJECT_SOURCE_DIR}/docs/rtl_gen.md -P ${GEN}/splice_table.cmake
    DEPENDS rtl_gen_cosim_generality_test
    COMMENT "Measuring the generality suite into docs/rtl_gen.md"
    VERBATIM)
endif()
