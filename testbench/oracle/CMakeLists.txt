# Oracle stages from a synthetic sequence's ground truth (`navion run --stage X=oracle`).
add_library(navion_oracle
  synthetic_truth.cpp
  oracle_track.cpp
  oracle_match.cpp
  oracle_imu.cpp
  oracle_init.cpp)
target_include_directories(navion_oracle PUBLIC ${NAVION_TESTBENCH_INCLUDE})
target_link_libraries(navion_oracle PUBLIC navion_synth navion_golden_vfe navion_golden_be)
target_compile_features(navion_oracle PUBLIC cxx_std_20)
