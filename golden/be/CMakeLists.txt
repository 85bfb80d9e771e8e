# Golden back end: fixed-lag smoother with structureless vision factors, IMU
# factors and a marginalization prior, block-sparse Cholesky (paper 2.3, 4.3).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(navion_golden_be
  src/state.cpp
  src/params.cpp
  src/linear_system.cpp
  src/cholesky.cpp
  src/imu_factor.cpp
  src/smart_factor.cpp
  src/stereo_factor.cpp
  src/mono_factor.cpp
  src/prior_factor.cpp
  src/zero_velocity_factor.cpp
  src/zero_motion_factor.cpp
  src/marginalization.cpp
  src/smoother.cpp
  src/stage.cpp)
target_include_directories(navion_golden_be PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_golden_be PUBLIC navion_golden_ife navion_golden_common Eigen3::Eigen)
target_compile_features(navion_golden_be PUBLIC cxx_std_20)

add_subdirectory(tests)
add_subdirectory(bench)
