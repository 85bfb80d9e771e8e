# scripts/handoff.sh: the macro list against rtl_gen's memories of every
# kernel built (unit), and the whole flow on fc_compress (e2e: Yosys,
# OpenSTA, Verilator, synth_xilinx; about a minute on one core).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Only where the RTL is built (not the sanitizer or g++ builds).
if(TARGET fc_compress_rtl)
  add_test(NAME handoff_macros_test
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/handoff_macros_test.py ${CMAKE_BINARY_DIR} -v)
  set_tests_properties(handoff_macros_test PROPERTIES LABELS unit TIMEOUT 120)
  add_test(NAME handoff_flow_test
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/handoff_flow_test.py
                   ${CMAKE_BINARY_DIR}/hls/fc/fc_compress_rtl -v)
  set_tests_properties(handoff_flow_test PROPERTIES LABELS e2e TIMEOUT 300)
endif()
# The macro models against rtl_gen's arrays under Verilator (same cycles,
# same writes): 1r1w RAMs (fc_compress), ROMs and a RAM with initial
# contents (chip_config), one-port RAMs with byte lanes (gv_mono). Label
# bench: about 5 min of this 2-core machine, mostly Verilating the models.
if(TARGET fc_compress_rtl AND TARGET chip_config_rtl AND TARGET gv_mono_rtl)
  add_test(NAME handoff_macro_sim_test
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/handoff_macro_sim_test.py
                   ${CMAKE_BINARY_DIR}/hls/fc/fc_compress_rtl ${CMAKE_BINARY_DIR}/hls/chip/chip_config_rtl
                   ${CMAKE_BINARY_DIR}/hls/gv/gv_mono_rtl -v)
  set_tests_properties(handoff_macro_sim_test PROPERTIES LABELS bench TIMEOUT 1800)
endif()
