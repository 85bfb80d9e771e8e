# C simulation against golden's remap on rendered frames (unit), and the
# small top's RTL against its C simulation, bit-exact, with cycles (cosim);
# the fused UR + FC top against UR then FC, and its RTL (cosim).
navion_add_gtest(NAME ur_remap_csim_test SOURCES ur_remap_csim_test.cpp
  LIBS ur_remap_csim fc_compress_csim fc_decompress_csim navion_ur_grid navion_synth navion_test_common
  LABELS unit)
if(ur_remap_small_RTL_AVAILABLE)
  navion_add_gtest(NAME ur_cosim_test SOURCES ur_cosim_test.cpp
    LIBS ur_remap_small_csim ur_remap_small_rtl navion_test_common LABELS cosim)
  navion_verilog_check(ur_remap_small)
endif()
if(ur_remap_fc_small_RTL_AVAILABLE)
  navion_add_gtest(NAME ur_fc_cosim_test SOURCES ur_fc_cosim_test.cpp
    LIBS ur_remap_fc_small_csim ur_remap_fc_small_rtl ur_remap_small_csim navion_test_common LABELS cosim)
  navion_verilog_check(ur_remap_fc_small)
endif()
