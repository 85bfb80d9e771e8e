# The hostile-input probe suite (see probe_test.cpp).
navion_add_gtest(NAME navion_hostile_probe_test
  SOURCES probe_test.cpp probe_run.cpp probe_cases.cpp probe_files.cpp
  LIBS navion_dataset navion_golden_vio nlohmann_json::nlohmann_json opencv_core
  LABELS unit TIMEOUT 240)
target_compile_definitions(navion_hostile_probe_test PRIVATE NAVION_CLI="$<TARGET_FILE:navion>")
add_dependencies(navion_hostile_probe_test navion)
