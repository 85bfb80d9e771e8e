# One GoogleTest binary per file. References: central differences, dense
# null-space projection and Schur complements, Eigen's Cholesky, simulated truth.
foreach(t imu_factor stereo_factor mono_factor cholesky marginalization smoother pose_covariance
    params zupt_factor)
  navion_add_gtest(NAME golden_be_${t}_test SOURCES ${t}_test.cpp LIBS navion_golden_be LABELS unit)
endforeach()
target_compile_definitions(golden_be_params_test PRIVATE NAVION_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
