# What every block's kernels share: the HLS directive macros
# (navion/hls_pragmas.h), the xorshift32 generator (navion/common/lfsr.h);
# and, for the tests of several blocks, the test helpers under
# tests/include (navion/test/*.h).
add_library(navion_hls_common INTERFACE)
target_include_directories(navion_hls_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_hls_common INTERFACE navion_types)

# Test-only: rendered and synthetic frames, cosim figures. Never linked by
# a product target.
add_library(navion_test_common INTERFACE)
target_include_directories(navion_test_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/tests/include)
target_link_libraries(navion_test_common INTERFACE navion_hls_common opencv_core opencv_imgproc nlohmann_json::nlohmann_json)

# The Verilog of a kernel linted (verilator -Wall) and put through Yosys
# coarse synthesis (label cosim).
function(navion_verilog_check k)
  get_target_property(flist ${k}_rtl NAVION_RTL_FILELIST)
  add_test(NAME hls_verilog_${k} COMMAND ${PROJECT_SOURCE_DIR}/rtl_gen/tests/check_verilog.sh ${flist} ${k})
  set_tests_properties(hls_verilog_${k} PROPERTIES LABELS cosim TIMEOUT 300)
endfunction()
