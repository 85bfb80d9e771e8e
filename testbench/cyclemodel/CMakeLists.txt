# The VFE cycle model: workload recording stages and the linear model of RTL
# cycles per kernel call (config/cycle_model.json, compiled in).
set(_model ${PROJECT_SOURCE_DIR}/config/cycle_model.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_model})
file(READ ${_model} NAVION_CYCLE_MODEL_JSON)
configure_file(src/builtin_model.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_model.cpp @ONLY)

add_library(navion_cyclemodel
  src/workload.cpp
  src/workload_stages.cpp
  src/cycle_model.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_model.cpp)
target_include_directories(navion_cyclemodel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_cyclemodel PUBLIC navion_golden_vfe nlohmann_json::nlohmann_json
  PRIVATE navion_common Eigen3::Eigen)

add_subdirectory(tests)
