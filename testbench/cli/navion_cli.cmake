# The `navion` program. Included from testbench/CMakeLists.txt so that the binary is
# $BUILD/testbench/navion. To add a subcommand: write cli/<name>_command.cpp with
# NAVION_REGISTER_COMMAND(...), add <name> to NAVION_CLI_COMMANDS and its libraries
# to NAVION_CLI_LIBS.
set(NAVION_CLI_COMMANDS synth eval info run qor regmap config chip_report cycles sweep adapt)
set(NAVION_CLI_LIBS navion_dataset navion_synth navion_eval navion_golden_vio navion_run navion_stages navion_qor
  navion_chip_config navion_chip_frontend navion_chip_pipeline navion_cyclemodel navion_sweep)

# The VFE stage adapters (golden | csim | rtl per stage, testbench/stages).
add_subdirectory(stages)

set(_navion_cli_sources ${CMAKE_CURRENT_LIST_DIR}/main.cpp ${CMAKE_CURRENT_LIST_DIR}/command.cpp)
foreach(cmd ${NAVION_CLI_COMMANDS})
  list(APPEND _navion_cli_sources ${CMAKE_CURRENT_LIST_DIR}/${cmd}_command.cpp)
endforeach()
add_executable(navion ${_navion_cli_sources})
target_include_directories(navion PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(navion PRIVATE ${NAVION_CLI_LIBS} CLI11::CLI11)

# docs/config.md regenerated from the range table of the parameter structs
# (golden_vio_config_reference_test checks that the committed page is current).
add_custom_target(config_doc
  COMMAND navion config --markdown ${PROJECT_SOURCE_DIR}/docs/config.md
  COMMENT "Regenerating docs/config.md"
  VERBATIM)
add_dependencies(config_doc navion)

# Runs the golden VIO over one EuRoC-format sequence and prints its error
# against the sequence's ground truth.
add_executable(golden_vio_eval ${CMAKE_CURRENT_LIST_DIR}/golden_vio_eval.cpp)
target_link_libraries(golden_vio_eval PRIVATE navion_run navion_eval)
