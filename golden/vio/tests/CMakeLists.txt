navion_add_gtest(NAME golden_vio_config_test SOURCES config_test.cpp LIBS navion_golden_vio LABELS unit)
target_compile_definitions(golden_vio_config_test PRIVATE NAVION_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
# Against analytic motion and a still IMU with known gravity, biases and velocity.
navion_add_gtest(NAME golden_vio_initializer_test SOURCES initializer_test.cpp
  LIBS navion_golden_vio LABELS unit)
target_include_directories(golden_vio_initializer_test PRIVATE ${PROJECT_SOURCE_DIR}/golden/ife/tests)
# The range table: every numeric key has a range holding its default, loading
# rejects values outside it, docs/config.md is current.
navion_add_gtest(NAME golden_vio_config_reference_test SOURCES config_reference_test.cpp
  LIBS navion_golden_vio LABELS unit)
target_compile_definitions(golden_vio_config_reference_test PRIVATE
  NAVION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# parallax_px against the projections of points at known depth.
navion_add_gtest(NAME golden_vio_keyframe_diagnostics_test SOURCES keyframe_diagnostics_test.cpp
  LIBS navion_golden_vio LABELS unit)
# The stationarity detector on generated IMU samples (rest with vibration, slow motion) and tracks.
navion_add_gtest(NAME golden_vio_stationarity_test SOURCES stationarity_test.cpp
  LIBS navion_golden_vio LABELS unit)
