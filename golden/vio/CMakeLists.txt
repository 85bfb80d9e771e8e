# Golden VIO pipeline: VFE + IFE + BE frame by frame, and its initializer.
add_library(navion_golden_vio
  src/config.cpp
  src/config_reference.cpp
  src/initializer.cpp
  src/keyframe_diagnostics.cpp
  src/pipeline.cpp
  src/stationarity.cpp)
target_include_directories(navion_golden_vio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_golden_vio PUBLIC navion_golden_be navion_golden_vfe navion_golden_ife
  navion_golden_common navion_common)
target_compile_features(navion_golden_vio PUBLIC cxx_std_20)

add_subdirectory(tests)
