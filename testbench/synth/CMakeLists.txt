# Synthetic stereo-inertial sequence generator.
add_library(navion_synth
  camera.cpp
  texture.cpp
  scene.cpp
  renderer.cpp
  trajectory.cpp
  spline_trajectory.cpp
  exposure.cpp
  fixed_pattern.cpp
  imu_model.cpp
  preset.cpp
  generator.cpp)
target_include_directories(navion_synth PUBLIC ${NAVION_TESTBENCH_INCLUDE})
target_link_libraries(navion_synth PUBLIC navion_dataset Eigen3::Eigen opencv_core)
# The renderer is the generator's hot loop; build it optimized even in debug builds.
set_source_files_properties(renderer.cpp texture.cpp PROPERTIES COMPILE_OPTIONS "-O3")
