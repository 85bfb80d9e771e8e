# Tests of the cycle model: fit and prediction (unit), and the calibrated
# model against the RTL VFE blocks through navion run (cosim; needs the
# full-size VFE models, NAVION_RTL_STAGES).
navion_add_gtest(NAME navion_cycle_model_test SOURCES cycle_model_test.cpp LIBS navion_cyclemodel
  LABELS unit)
if(NAVION_STAGES_RTL_FULL AND NAVION_STAGES_RTL_GV)
  navion_add_gtest(NAME navion_cycle_model_rtl_test SOURCES cycle_model_rtl_test.cpp
    LIBS nlohmann_json::nlohmann_json LABELS cosim TIMEOUT 300)
  target_compile_definitions(navion_cycle_model_rtl_test PRIVATE NAVION_CLI="$<TARGET_FILE:navion>")
  add_dependencies(navion_cycle_model_rtl_test navion)
endif()
