# The host side of the chip's register map (hls/chip): a VioConfig and
# Calibration as configuration-port writes and back, the CSV of the writes
# and the Markdown page docs/chip/register_map.md (`navion regmap`).
add_library(navion_chip_config
  register_writes.cpp
  register_map_doc.cpp)
target_include_directories(navion_chip_config PUBLIC ${NAVION_TESTBENCH_INCLUDE})
target_link_libraries(navion_chip_config PUBLIC navion_chip navion_golden_vio navion_common)

# The chip's front end as the pipeline's (chip_frontend.h), on the C
# simulation of navion_chip_vfe_top.
add_library(navion_chip_frontend chip_frontend.cpp)
target_include_directories(navion_chip_frontend PUBLIC ${NAVION_TESTBENCH_INCLUDE})
target_link_libraries(navion_chip_frontend PUBLIC navion_chip_config chip_vfe_csim navion_ur_grid
  navion_golden_vfe)

# docs/chip/register_map.md regenerated from the table (the unit test
# navion_chip_regmap_doc_test checks that the committed page is current).
add_custom_target(chip_regmap_doc
  COMMAND navion regmap --markdown ${PROJECT_SOURCE_DIR}/docs/chip/register_map.md
  COMMENT "Regenerating docs/chip/register_map.md"
  VERBATIM)
add_dependencies(chip_regmap_doc navion)

# The whole chip as the VIO (chip_pipeline.h), on the C simulation of
# navion_chip_top or, built with -DNAVION_CHIP_RTL=ON, its Verilated RTL
# (chip_binding.h).
if(TARGET chip_top_rtl)
  set(_chip_rtl_binding chip_binding_rtl.cpp)
else()
  set(_chip_rtl_binding chip_binding_no_rtl.cpp)
endif()
add_library(navion_chip_pipeline chip_pipeline.cpp chip_cycles.cpp chip_report.cpp
  chip_binding_csim.cpp chip_binding_lockstep.cpp ${_chip_rtl_binding})
target_include_directories(navion_chip_pipeline PUBLIC ${NAVION_TESTBENCH_INCLUDE})
target_link_libraries(navion_chip_pipeline PUBLIC navion_chip_frontend chip_top_csim navion_run
  navion_golden_vio nlohmann_json::nlohmann_json)
if(TARGET chip_top_rtl)
  target_link_libraries(navion_chip_pipeline PUBLIC chip_top_rtl)
  # rtl_gen's QoR of the top, for navion chip-report.
  set_source_files_properties(chip_binding_rtl.cpp PROPERTIES COMPILE_DEFINITIONS
    "NAVION_CHIP_TOP_QOR=\"${CMAKE_BINARY_DIR}/hls/chip/chip_top_rtl/chip_top.qor.json\"")
endif()
