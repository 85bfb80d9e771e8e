# navion sweep / navion adapt: grids of configuration overrides over
# sequences, each run a `navion run` process, locally or as a Slurm job array.
add_library(navion_sweep
  src/grid.cpp
  src/dataset_spec.cpp
  src/plan.cpp
  src/results.cpp
  src/process.cpp
  src/progress.cpp
  src/local_pool.cpp
  src/slurm_array.cpp
  src/sweep.cpp
  src/adapt.cpp)
target_include_directories(navion_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_sweep PUBLIC navion_golden_vio nlohmann_json::nlohmann_json yaml-cpp
  PRIVATE navion_synth navion_run navion_common)

add_subdirectory(tests)
