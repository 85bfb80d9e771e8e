# Testbench tests: one GoogleTest binary per file.
set(_tb ${NAVION_TESTBENCH_INCLUDE})
navion_add_gtest(NAME navion_dataset_csv_test SOURCES dataset_csv_test.cpp LIBS navion_dataset LABELS unit)
navion_add_gtest(NAME navion_dataset_reader_test SOURCES dataset_reader_test.cpp
  LIBS navion_dataset navion_synth opencv_imgcodecs LABELS unit)
navion_add_gtest(NAME navion_synth_camera_test SOURCES synth_camera_test.cpp
  LIBS navion_synth opencv_calib3d LABELS unit)
navion_add_gtest(NAME navion_synth_imu_test SOURCES synth_imu_test.cpp LIBS navion_synth LABELS unit)
navion_add_gtest(NAME navion_synth_sensor_test SOURCES synth_sensor_test.cpp LIBS navion_synth
  LABELS unit)
navion_add_gtest(NAME navion_synth_spline_test SOURCES synth_spline_test.cpp LIBS navion_synth
  LABELS unit)
navion_add_gtest(NAME navion_eval_test SOURCES eval_test.cpp LIBS navion_eval navion_synth LABELS unit)
# The golden VIO and its front end on generated sequences, against their ground truth.
navion_add_gtest(NAME golden_vio_e2e_test SOURCES vio_e2e_test.cpp
  LIBS navion_run navion_eval navion_synth LABELS e2e TIMEOUT 300)
# From a static start with IMU vibration, stereo and mono (zero-velocity updates, deferred mono vision).
navion_add_gtest(NAME golden_vio_rest_start_e2e_test SOURCES rest_start_e2e_test.cpp
  LIBS navion_run navion_eval navion_synth LABELS e2e TIMEOUT 300)
navion_add_gtest(NAME golden_vfe_synth_sequence_test SOURCES vfe_synth_sequence_test.cpp
  LIBS navion_golden_vfe navion_synth opencv_core opencv_imgproc opencv_calib3d opencv_video LABELS e2e)
target_include_directories(golden_vfe_synth_sequence_test PRIVATE ${PROJECT_SOURCE_DIR}/golden/vfe/tests)
# Rendering several full frames and writing sequences takes seconds: e2e.
navion_add_gtest(NAME navion_synth_render_test SOURCES synth_render_test.cpp
  LIBS navion_synth opencv_calib3d opencv_imgproc opencv_video LABELS e2e)
navion_add_gtest(NAME navion_synth_generator_test SOURCES synth_generator_test.cpp
  LIBS navion_synth navion_dataset LABELS e2e)
navion_add_gtest(NAME navion_cli_test SOURCES cli_test.cpp LIBS navion_eval opencv_imgcodecs LABELS e2e)
target_compile_definitions(navion_cli_test PRIVATE NAVION_CLI="$<TARGET_FILE:navion>")
add_dependencies(navion_cli_test navion)

navion_add_gtest(NAME navion_synth_trajectory_cli_test SOURCES synth_trajectory_cli_test.cpp
  LIBS navion_eval navion_synth LABELS e2e)
target_compile_definitions(navion_synth_trajectory_cli_test PRIVATE NAVION_CLI="$<TARGET_FILE:navion>")
add_dependencies(navion_synth_trajectory_cli_test navion)

navion_add_gtest(NAME navion_run_test SOURCES run_command_test.cpp LIBS navion_eval navion_synth opencv_imgcodecs
  LABELS e2e)
target_compile_definitions(navion_run_test PRIVATE NAVION_CLI="$<TARGET_FILE:navion>")
add_dependencies(navion_run_test navion)

# VFE stage selection and adapters (testbench/stages).
navion_add_gtest(NAME navion_stages_test SOURCES stages_test.cpp
  LIBS navion_stages fc_compress_csim fc_decompress_csim opencv_imgproc LABELS unit)
target_include_directories(navion_stages_test PRIVATE ${PROJECT_SOURCE_DIR}/testbench/stages/src)
if(NAVION_STAGES_RTL_GV)
  navion_add_gtest(NAME navion_vfe_stages_cosim_test SOURCES vfe_stages_cosim_test.cpp
    LIBS navion_stages navion_synth LABELS cosim TIMEOUT 600)
  target_link_libraries(navion_vfe_stages_cosim_test PRIVATE navion_test_common)
endif()
navion_add_gtest(NAME navion_vfe_stages_e2e_test SOURCES vfe_stages_e2e_test.cpp
  LIBS navion_stages navion_run navion_synth LABELS e2e TIMEOUT 300)
navion_add_gtest(NAME navion_run_stages_cli_test SOURCES run_stages_cli_test.cpp
  LIBS navion_stages LABELS unit)
target_compile_definitions(navion_run_stages_cli_test PRIVATE NAVION_CLI="$<TARGET_FILE:navion>")
add_dependencies(navion_run_stages_cli_test navion)

# IFE and BE stages (testbench/stages): C-sim against golden, and end to end.
navion_add_gtest(NAME navion_be_stages_test SOURCES be_stages_test.cpp LIBS navion_stages LABELS unit)
target_include_directories(navion_be_stages_test PRIVATE ${PROJECT_SOURCE_DIR}/testbench/stages/src
  ${PROJECT_SOURCE_DIR}/golden/be/tests)
target_link_libraries(navion_be_stages_test PRIVATE navion_be_tops ife_preintegrate_csim)
navion_add_gtest(NAME navion_be_stages_e2e_test SOURCES be_stages_e2e_test.cpp
  LIBS navion_stages navion_run navion_synth LABELS e2e TIMEOUT 300)
if(NAVION_STAGES_RTL_BE)
  target_compile_definitions(navion_be_stages_test PRIVATE NAVION_STAGES_RTL_BE=1)
  # be=rtl against be=csim on a few keyframes (the Verilated window tops:
  # only with -DNAVION_BE_WINDOW_RTL=ON, not in CI).
  navion_add_gtest(NAME navion_be_rtl_e2e_test SOURCES be_rtl_e2e_test.cpp
    LIBS navion_stages navion_run navion_synth LABELS cosim TIMEOUT 1800)
endif()
if(NAVION_STAGES_RTL_IFE)
  navion_add_gtest(NAME navion_ife_stage_cosim_test SOURCES ife_stage_cosim_test.cpp
    LIBS navion_stages LABELS cosim TIMEOUT 600)
  target_include_directories(navion_ife_stage_cosim_test PRIVATE ${PROJECT_SOURCE_DIR}/testbench/stages/src)
  target_link_libraries(navion_ife_stage_cosim_test PRIVATE ife_preintegrate_csim navion_be_tops)
endif()

# The chip's register map, host side (testbench/chip): encoding and decoding,
# the Markdown page, `navion regmap`.
navion_add_gtest(NAME navion_chip_register_writes_test SOURCES chip_register_writes_test.cpp
  LIBS navion_chip_config LABELS unit)
navion_add_gtest(NAME navion_chip_regmap_doc_test SOURCES chip_regmap_doc_test.cpp
  LIBS navion_chip_config LABELS unit)
target_compile_definitions(navion_chip_regmap_doc_test PRIVATE NAVION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
navion_add_gtest(NAME navion_chip_regmap_cli_test SOURCES chip_regmap_cli_test.cpp LABELS unit)
target_compile_definitions(navion_chip_regmap_cli_test PRIVATE NAVION_CLI="$<TARGET_FILE:navion>")
add_dependencies(navion_chip_regmap_cli_test navion)

# The chip's front end (navion_chip_vfe_top, C simulation) against the stage
# pipeline with the VFE in C simulation.
navion_add_gtest(NAME navion_chip_frontend_test SOURCES chip_frontend_test.cpp
  LIBS navion_chip_frontend navion_stages navion_run navion_synth LABELS e2e TIMEOUT 600)
navion_add_gtest(NAME navion_run_chip_cli_test SOURCES run_chip_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json LABELS e2e TIMEOUT 300)
target_compile_definitions(navion_run_chip_cli_test PRIVATE NAVION_CLI="$<TARGET_FILE:navion>")
add_dependencies(navion_run_chip_cli_test navion)
# run.json: killed runs never look complete, no mixing, write failures exit non-zero.
navion_add_gtest(NAME navion_run_folder_test SOURCES run_folder_test.cpp LABELS e2e TIMEOUT 120)
target_link_libraries(navion_run_folder_test PRIVATE navion_run navion_synth nlohmann_json::nlohmann_json)
target_compile_definitions(navion_run_folder_test PRIVATE NAVION_CLI="$<TARGET_FILE:navion>")
add_dependencies(navion_run_folder_test navion)
add_subdirectory(hostile)
navion_add_gtest(NAME navion_chip_top_test SOURCES chip_top_test.cpp
  LIBS navion_chip_pipeline navion_stages navion_run navion_synth LABELS e2e TIMEOUT 600)
navion_add_gtest(NAME navion_chip_report_test SOURCES chip_report_test.cpp
  LIBS navion_chip_pipeline LABELS unit)
# The whole chip's RTL against its C simulation (-DNAVION_CHIP_RTL=ON only).
if(TARGET chip_top_rtl)
  navion_add_gtest(NAME navion_chip_rtl_test SOURCES chip_rtl_test.cpp
    LIBS navion_chip_pipeline navion_synth LABELS e2e TIMEOUT 7200)
endif()

# The map navion run writes: golden's exported quality and the filter's rule,
# on simulated keyframes with planted outliers.
navion_add_gtest(NAME navion_map_filter_test SOURCES map_filter_test.cpp LIBS navion_run LABELS unit)
target_include_directories(navion_map_filter_test PRIVATE ${PROJECT_SOURCE_DIR}/golden/be/tests)

# Oracle stages (testbench/oracle) against the generator's geometry and motion.
navion_add_gtest(NAME navion_oracle_test SOURCES oracle_test.cpp
  LIBS navion_stages navion_oracle navion_synth LABELS unit TIMEOUT 300)
navion_add_gtest(NAME navion_oracle_run_e2e_test SOURCES oracle_run_e2e_test.cpp
  LIBS nlohmann_json::nlohmann_json LABELS e2e TIMEOUT 300)
target_compile_definitions(navion_oracle_run_e2e_test PRIVATE NAVION_CLI="$<TARGET_FILE:navion>")
add_dependencies(navion_oracle_run_e2e_test navion)
