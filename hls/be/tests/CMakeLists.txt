# C simulation (unit): the track memory against std::map, the
# linearization, solver, marginalization, retraction and step against
# golden/be. The tops' RTL against their C simulation, bit-exact, with
# cycles (cosim): the track memory, the band and dense solvers, prediction,
# retraction and the step always; with -DNAVION_BE_FACTOR_RTL=ON one IMU and
# one vision factor; with -DNAVION_BE_WINDOW_RTL=ON one keyframe through the
# window tops and through the one-module back end. Cycle figures at the
# maximum configuration (label bench).
set(_g ${PROJECT_SOURCE_DIR}/golden/be/tests)
function(_be_test name label)
  navion_add_gtest(NAME ${name} SOURCES ${name}.cpp LIBS navion_be_tops navion_golden_be ${ARGN} LABELS ${label})
  target_include_directories(${name} PRIVATE ${_g})
endfunction()
_be_test(be_track_csim_test unit)
_be_test(be_cholesky_csim_test unit)
_be_test(be_backend_csim_test unit)
_be_test(be_ops_csim_test unit)
_be_test(be_marginalize_csim_test unit)
_be_test(be_step_csim_test unit)

if(be_track_RTL_AVAILABLE)
  _be_test(be_track_cosim_test cosim be_track_rtl)
  _be_test(be_solve_cosim_test cosim be_solve_rtl be_dense_solve_rtl)
  _be_test(be_state_cosim_test cosim be_predict_rtl be_retract_rtl)
  _be_test(be_step_cosim_test cosim be_step_rtl)
  set(_fig_libs be_retract_rtl be_solve_rtl be_dense_solve_rtl)
  if(be_imu_factor_RTL_AVAILABLE)
    _be_test(be_factor_cosim_test cosim be_imu_factor_rtl be_vision_factor_rtl)
    list(APPEND _fig_libs be_imu_factor_rtl be_vision_factor_rtl)
  endif()
  _be_test(be_cosim_figures_test bench ${_fig_libs})
  if(be_imu_factor_RTL_AVAILABLE)
    target_compile_definitions(be_cosim_figures_test PRIVATE NAVION_BE_FACTOR_RTL=1)
  endif()
  if(be_linearize_RTL_AVAILABLE)
    _be_test(be_window_cosim_test cosim be_linearize_rtl be_marginalize_rtl be_solve_rtl be_retract_rtl)
    _be_test(be_module_cosim_test cosim be_module_csim be_module_rtl)
  endif()
endif()
