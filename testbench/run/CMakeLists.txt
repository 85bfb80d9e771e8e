# The golden VIO over a dataset sequence and the files a run writes (the
# `navion run` command, the VIO e2e tests, golden_vio_eval, the VIO bench).
add_library(navion_run
  run_vio.cpp
  outputs.cpp
  map_filter.cpp
  run_folder.cpp
  interrupt.cpp
  keyframe_log.cpp)
target_include_directories(navion_run PUBLIC ${NAVION_TESTBENCH_INCLUDE})
target_link_libraries(navion_run PUBLIC navion_golden_vio navion_dataset
  PRIVATE navion_eval nlohmann_json::nlohmann_json)
target_compile_definitions(navion_run PRIVATE NAVION_VERSION="${PROJECT_VERSION}")
