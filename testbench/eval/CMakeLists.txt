# Trajectory evaluation: association, alignment, ATE/RPE, TUM I/O, JSON, plots.
add_library(navion_eval
  trajectory.cpp
  align.cpp
  metrics.cpp
  plot.cpp)
target_include_directories(navion_eval PUBLIC ${NAVION_TESTBENCH_INCLUDE})
target_link_libraries(navion_eval
  PUBLIC navion_dataset navion_common Eigen3::Eigen nlohmann_json::nlohmann_json opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs)
