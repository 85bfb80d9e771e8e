# EuRoC ASL reader/writer and the in-memory sequence types (on navion_common's
# calibration and IMU sample).
set(NAVION_DATASET_PARSER_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/error.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/csv.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sensor_yaml.cpp
  CACHE INTERNAL "Parser sources, compiled again into the fuzz targets with coverage")
add_library(navion_dataset
  ${NAVION_DATASET_PARSER_SOURCES}
  types.cpp
  reader.cpp
  writer.cpp)
target_include_directories(navion_dataset PUBLIC ${NAVION_TESTBENCH_INCLUDE})
target_link_libraries(navion_dataset
  PUBLIC navion_common Eigen3::Eigen opencv_core
  PRIVATE opencv_imgcodecs yaml-cpp)
