# C simulation against an independent reference (unit), and the tops' RTL
# against their C simulation, bit-exact, with the module figures (cosim).
navion_add_gtest(NAME fc_compress_csim_test SOURCES fc_compress_csim_test.cpp
  LIBS fc_compress_csim fc_decompress_csim navion_test_common LABELS unit)
if(fc_compress_RTL_AVAILABLE)
  navion_add_gtest(NAME fc_cosim_test SOURCES fc_cosim_test.cpp
    LIBS fc_compress_csim fc_decompress_csim fc_compress_rtl fc_decompress_rtl navion_test_common LABELS cosim)
  foreach(k fc_compress fc_decompress)
    get_target_property(v ${k}_rtl NAVION_RTL_VERILOG)
    string(REPLACE ".v" ".qor.json" stats ${v})
    string(TOUPPER ${k} K)
    target_compile_definitions(fc_cosim_test PRIVATE NAVION_${K}_STATS="${stats}")
    navion_verilog_check(${k})
  endforeach()
endif()
