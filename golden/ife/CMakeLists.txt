# Golden IMU front end: preintegration between keyframes (Forster et al. 2015).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(navion_golden_ife
  src/params.cpp
  src/preintegration.cpp
  src/stage.cpp)
target_include_directories(navion_golden_ife PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_golden_ife PUBLIC navion_common navion_golden_common Eigen3::Eigen)
target_compile_features(navion_golden_ife PUBLIC cxx_std_20)

add_subdirectory(tests)
add_subdirectory(bench)
