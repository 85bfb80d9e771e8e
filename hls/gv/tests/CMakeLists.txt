# C simulation against golden's RANSAC (unit), and the tops' RTL against
# their C simulation, bit-exact, with cycles (cosim).
navion_add_gtest(NAME gv_ransac_csim_test SOURCES gv_ransac_csim_test.cpp
  LIBS gv_stereo_csim gv_mono_csim navion_golden_vfe LABELS unit)
if(gv_stereo_RTL_AVAILABLE)
  navion_add_gtest(NAME gv_cosim_test SOURCES gv_cosim_test.cpp
    LIBS gv_stereo_csim gv_mono_csim gv_stereo_rtl gv_mono_rtl navion_test_common LABELS cosim)
  navion_verilog_check(gv_stereo)
  navion_verilog_check(gv_mono)
endif()
