# C simulation against the golden front end on rendered frames (unit), and
# the small tops' RTL against their C simulation, bit-exact, with cycles
# (cosim).
navion_add_gtest(NAME ft_track_csim_test SOURCES ft_track_csim_test.cpp
  LIBS ft_pyramid_csim ft_track_csim fc_compress_csim fc_decompress_csim navion_golden_vfe navion_synth navion_test_common LABELS unit)
if(ft_track_small_RTL_AVAILABLE)
  navion_add_gtest(NAME ft_cosim_test SOURCES ft_cosim_test.cpp
    LIBS ft_pyramid_small_csim ft_track_small_csim ft_pyramid_small_rtl ft_track_small_rtl navion_test_common
    LABELS cosim)
  navion_verilog_check(ft_pyramid_small)
  navion_verilog_check(ft_track_small)
endif()
