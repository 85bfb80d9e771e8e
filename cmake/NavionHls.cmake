# navion_add_hls_kernel(NAME <n> TOP <function> SOURCES <files...>
#                       [INCLUDES <dirs...>] [LIBS <targets...>] [DEFINES <macros...>]
#                       [CLOCK_NS <ns>] [TRACE] [PROFILE] [MODEL_OPT <flag>]
#                       [VERILATOR_ARGS <args...>] [RTL_GEN_ARGS <args...>]
#                       [CLANG_ARGS <args...>] [RTL_SOURCES <files...>] [NO_RTL])
#
# One kernel source, two libraries a test links side by side:
#   <n>_csim  the kernel compiled natively (static library);
#   <n>_rtl   rtl_gen's Verilog for it, Verilated, with the generated header
#             <n>_rtl.h declaring rtl::<function>(...) with the kernel's
#             signature, rtl::<function>_cycles() and rtl::<function>_trace().
# The generated files are in ${CMAKE_CURRENT_BINARY_DIR}/<n>_rtl/
# (<n>.v, <n>.f file list, the report <n>.qor.json). The RTL library is only created
# for clang builds without NAVION_SANITIZE (Verilator models are not built
# under the sanitizers); <n>_RTL_AVAILABLE is set in the caller's scope.
#
# Verilator runs at build time through its own makefile (verilator --cc, then
# make V<n>__ALL.a): CMake's verilate() runs Verilator at configure time,
# before rtl_gen has produced the Verilog. All models share one runtime
# library, navion_verilated, so each model costs one compile.
# MODEL_OPT (e.g. -O0) replaces the optimization level of the Verilated C++ of
# this model only (default OPT_FAST=-O3 OPT_SLOW=-O1 OPT_GLOBAL=-O2), and
# VERILATOR_ARGS are added to Verilator's command line (e.g. --output-split
# 20000 --x-assign fast): for models of megabytes of Verilog, whose C++
# otherwise takes many minutes to compile. RTL_GEN_ARGS are added to rtl_gen's
# command line (e.g. --fp64-units add=4,mul=4: binary64 unit limits).
# CLANG_ARGS (e.g. -DN=8, -Wno-implicit-int) are given to both compilations
# of the kernel: the native <n>_csim and rtl_gen's front end (--clang-arg).
# .c sources are C17 in both (rtl_gen compiles .c files as C17), C++
# sources C++20.
# PROFILE (or -DNAVION_RTL_PROFILE=ON for every kernel) Verilates the model
# with -DNAVION_PROFILE (the FSM state on the port profile_state) and builds
# the wrapper with NAVION_RTL_PROFILE=1: every call counts its cycles per FSM
# state into $NAVION_QOR_DIR/<n>.profile.json (read by rtl_gen_qor --profile).
# RTL_SOURCES are compiled by rtl_gen with SOURCES but not into <n>_csim: the
# tops a top calls whose C simulation comes from other <k>_csim in LIBS.
# NO_RTL creates <n>_csim only (for a model built only on request).
# exit, _Exit, quick_exit and abort called by the kernel end the call, not the
# program: <n>_csim's references to them are renamed to navion_kernel_* (in
# the archive, after it is built: <cstdlib> undefines macros of those names),
# which throw navion::kernel_exit (rtl_gen/runtime/navion/kernel_exit.h), as
# rtl::<function>(...) does when the module ended on such a call.
include_guard(GLOBAL)
set(_NAVION_HLS_ROOT ${CMAKE_CURRENT_LIST_DIR}/.. CACHE INTERNAL "repository root seen by navion_add_hls_kernel")
option(NAVION_RTL_PROFILE "Build every RTL model with the FSM state profile (as PROFILE does)" OFF)

function(_navion_kernel_exit_runtime)
  if(TARGET navion_kernel_exit)
    return()
  endif()
  add_library(navion_kernel_exit STATIC ${_NAVION_HLS_ROOT}/rtl_gen/runtime/navion/kernel_exit.cpp)
  target_include_directories(navion_kernel_exit PUBLIC ${_NAVION_HLS_ROOT}/rtl_gen/runtime)
  set_target_properties(navion_kernel_exit PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

function(_navion_verilated_runtime)
  if(TARGET navion_verilated)
    return()
  endif()
  find_package(verilator REQUIRED HINTS /usr/share/verilator)
  set(root ${VERILATOR_ROOT}/include)
  add_library(navion_verilated STATIC ${root}/verilated.cpp ${root}/verilated_threads.cpp
    ${_NAVION_HLS_ROOT}/rtl_gen/runtime/navion/rtl_runtime.cpp ${_NAVION_HLS_ROOT}/rtl_gen/runtime/navion/qor_record.cpp)
  target_include_directories(navion_verilated SYSTEM PUBLIC ${root} ${root}/vltstd)
  target_include_directories(navion_verilated PUBLIC ${_NAVION_HLS_ROOT}/rtl_gen/runtime)
  # -w for Verilator's runtime only: the project's two files keep the
  # project's warnings (and NAVION_WERROR).
  set_source_files_properties(${root}/verilated.cpp ${root}/verilated_threads.cpp PROPERTIES COMPILE_OPTIONS -w)
  target_compile_options(navion_verilated PRIVATE -O2)
  target_compile_definitions(navion_verilated PUBLIC VM_COVERAGE=0 VM_SC=0)
  find_package(Threads REQUIRED)
  target_link_libraries(navion_verilated PUBLIC Threads::Threads)
  set_target_properties(navion_verilated PROPERTIES POSITION_INDEPENDENT_CODE ON)

  add_library(navion_verilated_fst STATIC ${root}/verilated_fst_c.cpp
    ${root}/gtkwave/fstapi.c ${root}/gtkwave/lz4.c ${root}/gtkwave/fastlz.c)
  target_include_directories(navion_verilated_fst PRIVATE ${root}/gtkwave)
  target_compile_definitions(navion_verilated_fst PRIVATE FST_CONFIG_INCLUDE="fst_config.h")
  target_compile_options(navion_verilated_fst PRIVATE -O2 -w)
  target_compile_definitions(navion_verilated_fst PUBLIC VM_TRACE=1 VM_TRACE_FST=1)
  find_package(ZLIB REQUIRED)
  target_link_libraries(navion_verilated_fst PUBLIC navion_verilated ZLIB::ZLIB)
endfunction()

function(navion_add_hls_kernel)
  cmake_parse_arguments(K "TRACE;PROFILE;NO_RTL" "NAME;TOP;CLOCK_NS;MODEL_OPT" "SOURCES;RTL_SOURCES;INCLUDES;LIBS;DEFINES;VERILATOR_ARGS;RTL_GEN_ARGS;CLANG_ARGS" ${ARGN})
  foreach(req NAME TOP SOURCES)
    if(NOT K_${req})
      message(FATAL_ERROR "navion_add_hls_kernel: ${req} is required")
    endif()
  endforeach()
  if(NOT K_CLOCK_NS)
    set(K_CLOCK_NS 10)
  endif()
  if(NAVION_RTL_PROFILE)
    set(K_PROFILE ON)
  endif()
  set(srcs)
  foreach(s ${K_SOURCES})
    get_filename_component(abs ${s} ABSOLUTE)
    list(APPEND srcs ${abs})
  endforeach()
  set(rtl_srcs ${srcs})
  foreach(s ${K_RTL_SOURCES})
    get_filename_component(abs ${s} ABSOLUTE)
    list(APPEND rtl_srcs ${abs})
  endforeach()
  set(incs)
  foreach(i ${K_INCLUDES})
    get_filename_component(abs ${i} ABSOLUTE)
    list(APPEND incs ${abs})
  endforeach()

  add_library(${K_NAME}_csim STATIC ${srcs})
  target_include_directories(${K_NAME}_csim PUBLIC ${incs})
  target_compile_definitions(${K_NAME}_csim PUBLIC ${K_DEFINES})
  # The RTL rounds a * b + c twice (binary64 multiply, then add), as the
  # x86-64 baseline does; no contraction into a fused multiply-add (rtl_gen
  # passes the same flag to its front end).
  target_compile_options(${K_NAME}_csim PRIVATE -ffp-contract=off ${K_CLANG_ARGS})
  set_target_properties(${K_NAME}_csim PROPERTIES C_STANDARD 17 C_STANDARD_REQUIRED ON)
  # C frames let navion::kernel_exit unwind through them.
  target_compile_options(${K_NAME}_csim PRIVATE $<$<COMPILE_LANGUAGE:C>:-fexceptions>)
  _navion_kernel_exit_runtime()
  target_link_libraries(${K_NAME}_csim PUBLIC navion_kernel_exit)
  if(NOT CMAKE_OBJCOPY)
    message(FATAL_ERROR "navion_add_hls_kernel: objcopy is needed to build ${K_NAME}_csim")
  endif()
  add_custom_command(TARGET ${K_NAME}_csim POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} --redefine-sym exit=navion_kernel_exit
            --redefine-sym _Exit=navion_kernel__Exit --redefine-sym quick_exit=navion_kernel_quick_exit
            --redefine-sym abort=navion_kernel_abort $<TARGET_FILE:${K_NAME}_csim>
    VERBATIM)
  if(K_LIBS)
    target_link_libraries(${K_NAME}_csim PUBLIC ${K_LIBS})
  endif()

  set(${K_NAME}_RTL_AVAILABLE OFF PARENT_SCOPE)
  if(K_NO_RTL OR NAVION_SANITIZE OR NAVION_TYPES_ONLY OR NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    return()
  endif()
  _navion_verilated_runtime()
  find_program(NAVION_MAKE NAMES make gmake REQUIRED)

  set(out ${CMAKE_CURRENT_BINARY_DIR}/${K_NAME}_rtl)
  set(obj ${out}/obj)
  set(inc_args)
  foreach(i ${incs})
    list(APPEND inc_args -I${i})
  endforeach()
  foreach(l ${K_LIBS})
    list(APPEND inc_args "--include-path=$<JOIN:$<TARGET_PROPERTY:${l},INTERFACE_INCLUDE_DIRECTORIES>,:>")
  endforeach()
  set(def_args)
  foreach(d ${K_DEFINES})
    list(APPEND def_args -D${d})
  endforeach()
  foreach(a ${K_CLANG_ARGS})
    list(APPEND def_args --clang-arg=${a})
  endforeach()
  add_custom_command(
    OUTPUT ${out}/${K_NAME}.v ${out}/${K_NAME}.f ${out}/${K_NAME}_rtl.h ${out}/${K_NAME}_rtl.cpp
    COMMAND rtl_gen --name ${K_NAME} --top ${K_TOP} --out ${out} --clock-ns ${K_CLOCK_NS}
            --depfile ${out}/${K_NAME}.d ${K_RTL_GEN_ARGS} ${inc_args} ${def_args} ${rtl_srcs}
    DEPENDS rtl_gen ${rtl_srcs}
    DEPFILE ${out}/${K_NAME}.d
    COMMENT "rtl_gen ${K_NAME} (${K_TOP})"
    COMMAND_EXPAND_LISTS VERBATIM)

  set(vflags --cc -O3 --x-assign unique --x-initial unique -Wno-fatal --Mdir ${obj} --prefix V${K_NAME} --top-module ${K_NAME})
  if(K_TRACE)
    list(APPEND vflags --trace-fst)
  endif()
  if(K_PROFILE)
    list(APPEND vflags -DNAVION_PROFILE)
  endif()
  list(APPEND vflags ${K_VERILATOR_ARGS})
  if(K_MODEL_OPT)
    set(model_opt OPT_FAST=${K_MODEL_OPT} OPT_SLOW=${K_MODEL_OPT} OPT_GLOBAL=${K_MODEL_OPT})
  else()
    set(model_opt OPT_FAST=-O3 OPT_SLOW=-O1 OPT_GLOBAL=-O2)
  endif()
  set(cxx ${CMAKE_CXX_COMPILER})
  if(CMAKE_CXX_COMPILER_LAUNCHER)
    set(objcache OBJCACHE=${CMAKE_CXX_COMPILER_LAUNCHER})
  else()
    set(objcache)
  endif()
  add_custom_command(
    OUTPUT ${obj}/V${K_NAME}__ALL.a ${obj}/V${K_NAME}.h
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${obj}
    COMMAND verilator ${vflags} -f ${out}/${K_NAME}.f
    COMMAND ${NAVION_MAKE} -s -C ${obj} -f V${K_NAME}.mk V${K_NAME}__ALL.a CXX=${cxx} ${objcache}
            VM_PARALLEL_BUILDS=0 ${model_opt}
    DEPENDS ${out}/${K_NAME}.v ${out}/${K_NAME}.f
    COMMENT "Verilating ${K_NAME}"
    VERBATIM)

  add_library(${K_NAME}_rtl STATIC ${out}/${K_NAME}_rtl.cpp ${obj}/V${K_NAME}.h)
  target_include_directories(${K_NAME}_rtl PUBLIC ${out} ${incs})
  target_include_directories(${K_NAME}_rtl PRIVATE ${obj})
  target_compile_definitions(${K_NAME}_rtl PUBLIC ${K_DEFINES})
  target_link_libraries(${K_NAME}_rtl PUBLIC ${obj}/V${K_NAME}__ALL.a navion_verilated ${K_LIBS})
  if(K_TRACE)
    target_compile_definitions(${K_NAME}_rtl PRIVATE NAVION_RTL_TRACE=1)
    target_link_libraries(${K_NAME}_rtl PUBLIC navion_verilated_fst)
  endif()
  if(K_PROFILE)
    target_compile_definitions(${K_NAME}_rtl PRIVATE NAVION_RTL_PROFILE=1)
  endif()
  set_target_properties(${K_NAME}_rtl PROPERTIES
    NAVION_RTL_VERILOG ${out}/${K_NAME}.v
    NAVION_RTL_FILELIST ${out}/${K_NAME}.f)
  set(${K_NAME}_RTL_AVAILABLE ON PARENT_SCOPE)
endfunction()
