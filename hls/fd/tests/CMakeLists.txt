# C simulation against independent references and the golden front end
# (unit), and the tops' RTL against their C simulation, bit-exact, with
# cycles and module figures (cosim).
navion_add_gtest(NAME fd_score_csim_test SOURCES fd_score_csim_test.cpp
  LIBS fd_score_csim navion_test_common LABELS unit)
navion_add_gtest(NAME fd_grid_csim_test SOURCES fd_grid_csim_test.cpp
  LIBS fd_detect_csim fd_select_csim fd_refine_csim fd_refine_small_csim navion_golden_vfe navion_synth
       navion_test_common LABELS unit)
if(fd_score_RTL_AVAILABLE)
  navion_add_gtest(NAME fd_score_cosim_test SOURCES fd_score_cosim_test.cpp
    LIBS fd_score_csim fd_score_rtl navion_test_common LABELS cosim)
  get_target_property(v fd_score_rtl NAVION_RTL_VERILOG)
  string(REPLACE ".v" ".qor.json" stats ${v})
  target_compile_definitions(fd_score_cosim_test PRIVATE NAVION_FD_SCORE_STATS="${stats}")
  navion_verilog_check(fd_score)
endif()
if(fd_detect_small_RTL_AVAILABLE)
  navion_add_gtest(NAME fd_grid_cosim_test SOURCES fd_grid_cosim_test.cpp
    LIBS fd_detect_small_csim fd_select_small_csim fd_refine_small_csim fd_detect_small_rtl fd_select_small_rtl
         fd_refine_small_rtl navion_test_common LABELS cosim)
  foreach(k fd_detect_small fd_select_small fd_refine_small)
    navion_verilog_check(${k})
  endforeach()
endif()
