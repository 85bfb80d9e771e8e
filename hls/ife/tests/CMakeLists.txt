# C simulation against golden/ife (unit), and the top's RTL against its C
# simulation, bit-exact, with cycles (cosim).
navion_add_gtest(NAME ife_math_csim_test SOURCES ife_math_csim_test.cpp LIBS navion_ife LABELS unit)
navion_add_gtest(NAME ife_so3_csim_test SOURCES ife_so3_csim_test.cpp LIBS navion_ife navion_golden_ife LABELS unit)
navion_add_gtest(NAME ife_covariance_csim_test SOURCES ife_covariance_csim_test.cpp LIBS navion_ife
  LABELS unit)
navion_add_gtest(NAME ife_preintegrate_csim_test SOURCES ife_preintegrate_csim_test.cpp
  LIBS ife_preintegrate_csim navion_golden_ife LABELS unit)
if(ife_preintegrate_RTL_AVAILABLE)
  navion_add_gtest(NAME ife_preintegrate_cosim_test SOURCES ife_preintegrate_cosim_test.cpp
    LIBS ife_preintegrate_csim ife_preintegrate_rtl LABELS cosim)
endif()
