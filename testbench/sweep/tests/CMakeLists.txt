# Tests of navion sweep: the grid (unit) and the local pool end to end.
navion_add_gtest(NAME navion_sweep_grid_test SOURCES grid_test.cpp LIBS navion_sweep LABELS unit)
navion_add_gtest(NAME navion_sweep_local_test SOURCES sweep_local_test.cpp
  LIBS nlohmann_json::nlohmann_json LABELS e2e TIMEOUT 300)
target_compile_definitions(navion_sweep_local_test PRIVATE NAVION_CLI="$<TARGET_FILE:navion>")
add_dependencies(navion_sweep_local_test navion)
# The Slurm path on a single-node Slurm the test starts (skipped without slurm-wlm).
navion_add_gtest(NAME navion_sweep_slurm_test SOURCES sweep_slurm_test.cpp
  LIBS nlohmann_json::nlohmann_json LABELS e2e TIMEOUT 400)
target_compile_definitions(navion_sweep_slurm_test PRIVATE NAVION_CLI="$<TARGET_FILE:navion>")
add_dependencies(navion_sweep_slurm_test navion)
navion_add_gtest(NAME navion_adapt_test SOURCES adapt_test.cpp
  LIBS nlohmann_json::nlohmann_json LABELS e2e TIMEOUT 300)
target_compile_definitions(navion_adapt_test PRIVATE NAVION_CLI="$<TARGET_FILE:navion>")
add_dependencies(navion_adapt_test navion)
