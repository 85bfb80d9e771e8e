# BE: the sliding-window back end in binary64 — the feature-track memory
# (navion/be/be_track_store.h), the fixed-pattern band system and its
# Cholesky solver (be_band.h, be_cholesky.h), the IMU and vision factors
# (be_imu_factor.h, be_vision_factor.h), window linearization, prior and
# marginalization (be_linearize.h, be_prior.h, be_marginalize.h), the states
# (be_state.h), the damped Gauss-Newton step (be_gn_step.h). The tops are at
# the chip's size (be_config.h), which the co-simulation runs too.
add_library(navion_be INTERFACE)
target_include_directories(navion_be INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_be INTERFACE navion_ife)

# rtl_gen settings of the BE tops. Binary64 units (rtl_gen --fp64-units,
# docs/rtl_gen.md): the schedulers keep to at most this many adders,
# multipliers, dividers and square-root units per top
# (docs/kernels/be_backend.md has the cycles and units against other
# limits). The solvers are left without a limit: their tiles need 17 units,
# and the limit would cost 10 % cycles.
set(NAVION_BE_FP64_UNITS "add=8,mul=8,div=2,sqrt=2" CACHE STRING
  "rtl_gen --fp64-units of the BE tops (add=N,mul=N,div=N,sqrt=N; empty: no limit)")
# Copies of a divider / square root in a pipelined loop (rtl_gen
# --fp64-copies): loops holding one go below its latency (16 / 30 cycles).
set(NAVION_BE_FP64_COPIES "2" CACHE STRING "rtl_gen --fp64-copies of the BE tops (1: none)")
set(_units --fp64-copies ${NAVION_BE_FP64_COPIES})
if(NAVION_BE_FP64_UNITS)
  list(APPEND _units --fp64-units ${NAVION_BE_FP64_UNITS})
endif()
# H and e of the system in a simple dual-port memory (one read and one write
# per cycle): the scatters of the factors run at II 1.
set(_dual_port --dual-port sys_h,sys_e)
# The factor tops' Verilated models are large (their C++ at -O2 took more
# than 15 minutes; at -O0 a minute or two): only on request, outside CI.
option(NAVION_BE_FACTOR_RTL "Verilate the BE IMU and vision factor tops (slow model builds)" OFF)
# The window tops (linearization of the whole window, marginalization, the
# back end as one module): about 2 MB of Verilog each; their Verilated C++
# is compiled at -O0 (and split into files), which makes the model build a
# few minutes instead of more than a quarter of an hour. Only on request,
# outside CI.
option(NAVION_BE_WINDOW_RTL "Verilate the BE linearization and marginalization tops (slow model builds)" OFF)
set(_big MODEL_OPT -O0 VERILATOR_ARGS --output-split 50000 --x-assign fast)
set(_factor_rtl NO_RTL)
if(NAVION_BE_FACTOR_RTL)
  set(_factor_rtl ${_big})
endif()
set(_window_rtl NO_RTL)
if(NAVION_BE_WINDOW_RTL)
  set(_window_rtl ${_big})
endif()

set(_t ${CMAKE_CURRENT_SOURCE_DIR}/tops)
function(_be_top name)
  navion_add_hls_kernel(NAME ${name} TOP navion_${name}_top SOURCES ${_t}/${name}_top.cpp LIBS navion_be ${ARGN})
  set(${name}_RTL_AVAILABLE ${${name}_RTL_AVAILABLE} PARENT_SCOPE)
endfunction()
_be_top(be_track)
_be_top(be_solve)
_be_top(be_dense_solve)
_be_top(be_predict RTL_GEN_ARGS ${_units})
_be_top(be_retract RTL_GEN_ARGS ${_units})
_be_top(be_step RTL_GEN_ARGS ${_units})
_be_top(be_imu_factor RTL_GEN_ARGS ${_units} ${_factor_rtl})
_be_top(be_vision_factor RTL_GEN_ARGS ${_units} ${_factor_rtl})
_be_top(be_linearize RTL_GEN_ARGS ${_units} ${_dual_port} ${_window_rtl})
# The marginalization reads the system the linearization top wrote (only the
# oldest keyframe's factors) and writes the prior.
_be_top(be_marginalize RTL_GEN_ARGS ${_units} ${_window_rtl})
# The back end as one module (be_module_top.cpp): the five phases of the
# host's sequencing share one pool of FP64 units and their registers. Its C
# simulation calls the phases' own tops.
navion_add_hls_kernel(NAME be_module TOP navion_be_module_top SOURCES ${_t}/be_module_top.cpp
  RTL_SOURCES ${_t}/be_linearize_top.cpp ${_t}/be_marginalize_top.cpp ${_t}/be_predict_top.cpp
              ${_t}/be_retract_top.cpp ${_t}/be_step_top.cpp
  LIBS navion_be be_linearize_csim be_marginalize_csim be_predict_csim be_retract_csim be_step_csim
  RTL_GEN_ARGS ${_units} ${_dual_port} ${_window_rtl})

# Every BE top in C simulation (navion's be=csim and the BE tests).
add_library(navion_be_tops INTERFACE)
target_link_libraries(navion_be_tops INTERFACE be_track_csim be_solve_csim be_dense_solve_csim be_predict_csim
  be_retract_csim be_step_csim be_imu_factor_csim be_vision_factor_csim be_linearize_csim be_marginalize_csim)

add_subdirectory(tests)
