# BE kernels in C simulation: the track memory against std::map, the
# linearization, solver, marginalization and retraction against golden/be.
navion_add_gtest(NAME hls_be_track_store_test SOURCES track_store_test.cpp LIBS navion_top_be_track_store
  LABELS unit)
if(EXISTS ${PROJECT_SOURCE_DIR}/golden/be/CMakeLists.txt)
  navion_add_gtest(NAME hls_be_cholesky_test SOURCES cholesky_test.cpp LIBS navion_top_be_solver navion_golden_be
    LABELS unit)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/golden/be/CMakeLists.txt)
  navion_add_gtest(NAME hls_be_backend_test SOURCES backend_test.cpp
    LIBS navion_top_be_backend navion_top_be_solver navion_top_be_track_store navion_golden_be LABELS unit)
  target_include_directories(hls_be_backend_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/golden/be/tests)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/golden/be/CMakeLists.txt)
  navion_add_gtest(NAME hls_be_ops_test SOURCES ops_test.cpp
    LIBS navion_top_be_backend navion_top_be_solver navion_top_be_track_store navion_golden_be LABELS unit)
  target_include_directories(hls_be_ops_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/golden/be/tests)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/golden/be/CMakeLists.txt)
  navion_add_gtest(NAME hls_be_marginalize_test SOURCES marginalize_test.cpp
    LIBS navion_top_be_backend navion_golden_be LABELS unit)
  target_include_directories(hls_be_marginalize_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()

# The track memory's RTL against its C simulation (Verilated, label cosim).
if(NOT NAVION_SANITIZE)
  if(NOT COMMAND navion_add_hls_kernel)
    include(${PROJECT_SOURCE_DIR}/cmake/NavionHls.cmake)
  endif()
  navion_add_hls_kernel(NAME be_track TOP navion_be_track_top
    SOURCES ${PROJECT_SOURCE_DIR}/hls/tops/be_track_store_top.cpp INCLUDES ${PROJECT_SOURCE_DIR}/hls/tops
    LIBS navion_kernels)
  if(be_track_RTL_AVAILABLE)
    navion_add_gtest(NAME hls_be_track_cosim_test SOURCES track_store_cosim_test.cpp
      LIBS be_track_csim be_track_rtl LABELS cosim)
  endif()
endif()

# The BE tops' RTL against their C simulation (Verilated, label cosim): the
# band and dense solvers, the prediction of a keyframe and the retraction of
# the window; with -DNAVION_BE_FACTOR_RTL=ON also one IMU factor and one
# vision factor, and the cycle figures (label bench).
if(NOT NAVION_SANITIZE)
  set(_be_tops ${PROJECT_SOURCE_DIR}/hls/tops)
  # Binary64 units of the BE tops (rtl_gen --fp64-units, docs/rtl_gen.md):
  # the schedulers keep to at most this many adders, multipliers, dividers
  # and square-root units per top (docs/kernels/be_backend.md has the
  # cycles and units against other limits). The solvers are left without a
  # limit: their tiles need 17 units, and the limit would cost 10 % cycles.
  set(NAVION_BE_FP64_UNITS "add=8,mul=8,div=2,sqrt=2" CACHE STRING
    "rtl_gen --fp64-units of the BE tops (add=N,mul=N,div=N,sqrt=N; empty: no limit)")
  # Copies of a divider / square root in a pipelined loop (rtl_gen
  # --fp64-copies): loops holding one go below its latency (16 / 30 cycles).
  set(NAVION_BE_FP64_COPIES "2" CACHE STRING "rtl_gen --fp64-copies of the BE tops (1: none)")
  set(_be_unit_args --fp64-copies ${NAVION_BE_FP64_COPIES})
  if(NAVION_BE_FP64_UNITS)
    list(APPEND _be_unit_args --fp64-units ${NAVION_BE_FP64_UNITS})
  endif()
  set(_be_units RTL_GEN_ARGS ${_be_unit_args})
  navion_add_hls_kernel(NAME be_solve TOP navion_be_solve_top
    SOURCES ${_be_tops}/be_solver_top.cpp INCLUDES ${_be_tops} LIBS navion_kernels)
  navion_add_hls_kernel(NAME be_dense_solve TOP navion_be_dense_solve_top
    SOURCES ${_be_tops}/be_solver_top.cpp INCLUDES ${_be_tops} LIBS navion_kernels)
  # The factor tops' Verilated models are large (their C++ at -O2 took more
  # than 15 minutes; at -O0 a minute or two): only on request, outside CI.
  option(NAVION_BE_FACTOR_RTL "Verilate the BE IMU and vision factor tops (slow model builds)" OFF)
  if(NAVION_BE_FACTOR_RTL)
    navion_add_hls_kernel(NAME be_imu TOP navion_be_imu_factor_top
      SOURCES ${_be_tops}/be_backend_top.cpp INCLUDES ${_be_tops} LIBS navion_kernels ${_be_units}
      MODEL_OPT -O0 VERILATOR_ARGS --output-split 50000 --x-assign fast)
    navion_add_hls_kernel(NAME be_vision TOP navion_be_vision_factor_top
      SOURCES ${_be_tops}/be_backend_top.cpp INCLUDES ${_be_tops} LIBS navion_kernels ${_be_units}
      MODEL_OPT -O0 VERILATOR_ARGS --output-split 50000 --x-assign fast)
  endif()
  # The window tops (linearization of the whole window, marginalization):
  # about 2 MB of Verilog each; their Verilated C++ is compiled at -O0 (and
  # split into files), which makes the model build a few minutes instead of
  # more than a quarter of an hour. Only on request, outside CI.
  option(NAVION_BE_WINDOW_RTL "Verilate the BE linearization and marginalization tops (slow model builds)" OFF)
  if(NAVION_BE_WINDOW_RTL)
    # H and e of the system in a simple dual-port memory (one read and one
    # write per cycle): the scatters of the factors run at II 1.
    navion_add_hls_kernel(NAME be_linearize TOP navion_be_linearize_top
      SOURCES ${_be_tops}/be_backend_top.cpp INCLUDES ${_be_tops} LIBS navion_kernels
      RTL_GEN_ARGS ${_be_unit_args} --dual-port sys_h,sys_e
      MODEL_OPT -O0 VERILATOR_ARGS --output-split 50000 --x-assign fast)
    # The marginalization reads the system the linearization top wrote (only
    # the oldest keyframe's factors) and writes the prior.
    navion_add_hls_kernel(NAME be_marginalize TOP navion_be_marginalize_top
      SOURCES ${_be_tops}/be_backend_top.cpp INCLUDES ${_be_tops} LIBS navion_kernels
      RTL_GEN_ARGS ${_be_unit_args}
      MODEL_OPT -O0 VERILATOR_ARGS --output-split 50000 --x-assign fast)
    # The back end as one module (be_module_top.h): the five phases of the
    # host's sequencing share one pool of FP64 units and their registers.
    navion_add_hls_kernel(NAME be_module TOP navion_be_module_top
      SOURCES ${_be_tops}/be_module_top.cpp ${_be_tops}/be_backend_top.cpp ${_be_tops}/be_step_top.cpp
      INCLUDES ${_be_tops} LIBS navion_kernels
      RTL_GEN_ARGS ${_be_unit_args} --dual-port sys_h,sys_e
      MODEL_OPT -O0 VERILATOR_ARGS --output-split 50000 --x-assign fast)
  endif()
  navion_add_hls_kernel(NAME be_predict TOP navion_be_predict_top
    SOURCES ${_be_tops}/be_backend_top.cpp INCLUDES ${_be_tops} LIBS navion_kernels ${_be_units})
  navion_add_hls_kernel(NAME be_retract TOP navion_be_retract_top
    SOURCES ${_be_tops}/be_backend_top.cpp INCLUDES ${_be_tops} LIBS navion_kernels ${_be_units})
endif()
if(NOT NAVION_SANITIZE AND be_solve_RTL_AVAILABLE AND be_dense_solve_RTL_AVAILABLE
   AND EXISTS ${PROJECT_SOURCE_DIR}/golden/be/CMakeLists.txt)
  navion_add_gtest(NAME hls_be_solver_cosim_test SOURCES solver_cosim_test.cpp
    LIBS be_solve_csim be_solve_rtl be_dense_solve_rtl navion_top_be_track_store navion_golden_be LABELS cosim)
  target_include_directories(hls_be_solver_cosim_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/golden/be/tests)
endif()
if(NOT NAVION_SANITIZE AND be_predict_RTL_AVAILABLE AND be_retract_RTL_AVAILABLE
   AND EXISTS ${PROJECT_SOURCE_DIR}/golden/be/CMakeLists.txt)
  navion_add_gtest(NAME hls_be_state_cosim_test SOURCES state_cosim_test.cpp
    LIBS be_predict_csim be_predict_rtl be_retract_rtl navion_top_be_track_store navion_golden_be LABELS cosim)
  target_include_directories(hls_be_state_cosim_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/golden/be/tests)
endif()
if(NOT NAVION_SANITIZE AND be_imu_RTL_AVAILABLE AND be_vision_RTL_AVAILABLE
   AND EXISTS ${PROJECT_SOURCE_DIR}/golden/be/CMakeLists.txt)
  navion_add_gtest(NAME hls_be_factor_cosim_test SOURCES factor_cosim_test.cpp
    LIBS be_imu_csim be_imu_rtl be_vision_rtl navion_top_be_track_store navion_golden_be LABELS cosim)
  target_include_directories(hls_be_factor_cosim_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/golden/be/tests)
endif()
# One keyframe at the figures' world on the window tops' RTL (linearization,
# solve, retraction, marginalization), bit-exact against C-sim, with its
# cycles: only with -DNAVION_BE_WINDOW_RTL=ON.
if(NOT NAVION_SANITIZE AND be_linearize_RTL_AVAILABLE AND be_marginalize_RTL_AVAILABLE AND be_solve_RTL_AVAILABLE
   AND be_retract_RTL_AVAILABLE AND EXISTS ${PROJECT_SOURCE_DIR}/golden/be/CMakeLists.txt)
  navion_add_gtest(NAME hls_be_window_cosim_test SOURCES window_cosim_test.cpp
    LIBS be_linearize_csim be_solve_csim be_linearize_rtl be_marginalize_rtl be_solve_rtl be_retract_rtl navion_top_be_track_store
         navion_golden_be LABELS cosim)
  target_include_directories(hls_be_window_cosim_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/golden/be/tests)
endif()
# The same keyframe through the one-module back end's RTL, phase by phase,
# against the phases' own tops in C-sim: only with -DNAVION_BE_WINDOW_RTL=ON.
if(NOT NAVION_SANITIZE AND be_module_RTL_AVAILABLE AND EXISTS ${PROJECT_SOURCE_DIR}/golden/be/CMakeLists.txt)
  navion_add_gtest(NAME hls_be_module_cosim_test SOURCES module_cosim_test.cpp
    LIBS be_module_csim be_module_rtl navion_top_be_track_store navion_golden_be LABELS cosim)
  target_include_directories(hls_be_module_cosim_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/golden/be/tests)
endif()
# Cycle figures of the same RTL at the maximum configuration (label bench):
# the solver and the retraction, with NAVION_BE_FACTOR_RTL the factors too.
if(TARGET hls_be_solver_cosim_test AND TARGET hls_be_state_cosim_test)
  set(_be_fig_libs be_solve_csim be_predict_csim be_retract_rtl be_solve_rtl be_dense_solve_rtl)
  if(TARGET hls_be_factor_cosim_test)
    list(APPEND _be_fig_libs be_imu_rtl be_vision_rtl)
  endif()
  navion_add_gtest(NAME hls_be_cosim_figures SOURCES cosim_figures_test.cpp
    LIBS ${_be_fig_libs} navion_top_be_track_store navion_golden_be LABELS bench)
  target_include_directories(hls_be_cosim_figures PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/golden/be/tests)
  if(TARGET hls_be_factor_cosim_test)
    target_compile_definitions(hls_be_cosim_figures PRIVATE NAVION_BE_FACTOR_RTL=1)
  endif()
endif()
# The back end's damped Gauss-Newton step (keyframe control, gn_step.h):
# C-sim against golden's solve_step (unit), RTL against C-sim (cosim).
if(EXISTS ${PROJECT_SOURCE_DIR}/golden/be/CMakeLists.txt)
  navion_add_gtest(NAME hls_be_step_test SOURCES step_test.cpp
    LIBS navion_top_be_step navion_top_be_track_store navion_golden_be LABELS unit)
  target_include_directories(hls_be_step_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/golden/be/tests)
endif()
if(NOT NAVION_SANITIZE)
  navion_add_hls_kernel(NAME be_step TOP navion_be_step_top
    SOURCES ${PROJECT_SOURCE_DIR}/hls/tops/be_step_top.cpp INCLUDES ${PROJECT_SOURCE_DIR}/hls/tops LIBS navion_kernels
    ${_be_units})
  if(be_step_RTL_AVAILABLE AND EXISTS ${PROJECT_SOURCE_DIR}/golden/be/CMakeLists.txt)
    navion_add_gtest(NAME hls_be_step_cosim_test SOURCES step_cosim_test.cpp
      LIBS be_step_csim be_step_rtl navion_top_be_track_store navion_golden_be LABELS cosim)
    target_include_directories(hls_be_step_cosim_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
      ${PROJECT_SOURCE_DIR}/golden/be/tests)
  endif()
endif()
