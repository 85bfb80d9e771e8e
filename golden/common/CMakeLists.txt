# The base of golden and testbench.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)

# navion_common (include/navion/common, namespace navion): the data types
# golden and testbench both speak: rig calibration, IMU sample, timestamped
# pose and trajectory, timestamp printing, atomic file writing. Eigen only.
add_library(navion_common
  src/atomic_file.cpp
  src/calibration.cpp
  src/time.cpp)
target_include_directories(navion_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_common PUBLIC Eigen3::Eigen)
target_compile_features(navion_common PUBLIC cxx_std_20)

# navion_golden_common (include/navion/golden/common): utilities of the golden
# reference: camera model, EuRoC calibration, YAML parameter loading.
add_library(navion_golden_common
  src/camera.cpp
  src/euroc.cpp
  src/yaml_params.cpp)
target_include_directories(navion_golden_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_golden_common PUBLIC navion_common Eigen3::Eigen yaml-cpp)
target_compile_features(navion_golden_common PUBLIC cxx_std_20)

navion_add_gtest(NAME golden_common_camera_test SOURCES tests/camera_test.cpp
  LIBS navion_golden_common ${OpenCV_LIBS} LABELS unit)
navion_add_gtest(NAME golden_common_yaml_test SOURCES tests/yaml_params_test.cpp
  LIBS navion_golden_common LABELS unit)
navion_add_gtest(NAME golden_common_atomic_file_test SOURCES tests/atomic_file_test.cpp
  LIBS navion_common LABELS unit)
