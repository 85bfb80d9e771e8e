# C simulation against the golden front end on rendered frames (unit), and
# the small top's RTL against its C simulation, bit-exact, with cycles
# (cosim).
navion_add_gtest(NAME sm_match_csim_test SOURCES sm_match_csim_test.cpp
  LIBS sm_match_csim fc_compress_csim fc_decompress_csim navion_golden_vfe navion_synth navion_test_common
  LABELS unit)
if(sm_match_small_RTL_AVAILABLE)
  navion_add_gtest(NAME sm_cosim_test SOURCES sm_cosim_test.cpp
    LIBS sm_match_small_csim sm_match_small_rtl navion_test_common LABELS cosim)
  navion_verilog_check(sm_match_small)
endif()
