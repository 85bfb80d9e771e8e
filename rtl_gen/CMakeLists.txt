# rtl_gen: the HLS back end (C++ kernel -> LLVM IR -> FSMD -> Verilog + Verilator wrapper).
if(NOT COMMAND navion_add_hls_kernel)
  include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/NavionHls.cmake)
endif()

find_package(LLVM 16 REQUIRED CONFIG HINTS /usr/lib/llvm-16/lib/cmake/llvm)

set(RTL_GEN_STAGES
  diagnostics
  naming
  frontend
  pass_pipeline
  aggregate_split
  global_struct_split
  struct_copy
  struct_param_split
  alloca_loads
  legality
  array_partition
  param_partition
  fp_lowering
  memory_lowering
  memory_sharing
  delay_model
  div_by_constant
  mul_by_constant
  dead_bit_uses
  cdfg
  scheduler
  modulo_scheduler
  loop_flatten
  unit_limits
  unit_binding
  fsm_builder
  register_sharing
  expr_printer
  pipeline_emitter
  shared_unit_emitter
  verilog_emitter
  stream_ports
  hierarchy
  dataflow_region
  signature
  wrapper_emitter
  top_function
  pointer_select
  pointer_globals
  write_only_globals
  kernel_exit
  shared_functions
  kernel_compiler
  qor_report
  pass_registry
)
set(RTL_GEN_CORE_SOURCES)
foreach(stage ${RTL_GEN_STAGES})
  list(APPEND RTL_GEN_CORE_SOURCES src/${stage}.cpp)
endforeach()

add_library(rtl_gen_core STATIC ${RTL_GEN_CORE_SOURCES})
target_include_directories(rtl_gen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(rtl_gen_core SYSTEM PUBLIC ${LLVM_INCLUDE_DIRS})
separate_arguments(RTL_GEN_LLVM_DEFS NATIVE_COMMAND "${LLVM_DEFINITIONS}")
target_compile_definitions(rtl_gen_core PUBLIC ${RTL_GEN_LLVM_DEFS}
  NAVION_RTL_LIB_DIR="${CMAKE_CURRENT_SOURCE_DIR}/lib"
  NAVION_CLANG="${LLVM_TOOLS_BINARY_DIR}/clang++")
target_link_libraries(rtl_gen_core PUBLIC LLVM)

# The tests' helpers (scratch directories, pass test states): header only.
add_library(rtl_gen_test_support INTERFACE)
target_include_directories(rtl_gen_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/tests/support)

add_executable(rtl_gen src/main.cpp)
target_link_libraries(rtl_gen PRIVATE rtl_gen_core)

# One GoogleTest binary per stage test (label unit).
foreach(stage naming frontend pass_pipeline legality memory_lowering delay_model cdfg scheduler modulo_scheduler verilog_emitter
              signature wrapper_emitter unit_binding unit_limits mul_by_constant loop_flatten shared_functions
              kernel_exit)
  navion_add_gtest(NAME rtl_gen_${stage}_test SOURCES src/${stage}_test.cpp LIBS rtl_gen_core rtl_gen_test_support
                   LABELS unit)
endforeach()

navion_add_gtest(NAME rtl_gen_dead_bit_uses_test SOURCES src/dead_bit_uses_test.cpp LIBS rtl_gen_core rtl_gen_test_support
                 LABELS unit)

# Stage tests on kernel and IR files under tests/passes/<stage>/.
foreach(stage fsm_builder register_sharing expr_printer memory_sharing)
  navion_add_gtest(NAME rtl_gen_${stage}_test SOURCES src/${stage}_test.cpp LIBS rtl_gen_core LABELS unit)
  target_compile_definitions(rtl_gen_${stage}_test PRIVATE
    RTL_GEN_PASSES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tests/passes"
    NAVION_HLS_INCLUDE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../hls/common/include")
endforeach()

find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(rtl_gen_delay_model_test PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(rtl_gen_delay_model_test PRIVATE
  RTL_GEN_FP64_UNITS="${CMAKE_CURRENT_SOURCE_DIR}/lib/fp64/fp64_units.json")

add_subdirectory(tests)

# The IEEE-754 binary64 operator library and its co-simulation against the host.
add_subdirectory(lib/fp64)

# QoR report: gate counts (Yosys), the rtl_gen_qor tool / `navion qor`, their tests.
add_subdirectory(qor)
