# QoR report tests: the JSON rtl_gen writes against the Verilog (unit), the
# merge/table tool and the Yosys gate flow on small modules (unit), measured
# against scheduled cycles on generated kernels (cosim).
navion_add_gtest(NAME rtl_gen_qor_report_test SOURCES qor_report_test.cpp
  LIBS rtl_gen_core rtl_gen_test_support nlohmann_json::nlohmann_json LABELS unit)
navion_add_gtest(NAME rtl_gen_qor_tool_test SOURCES qor_tool_test.cpp LIBS navion_qor rtl_gen_test_support LABELS unit)

# Needs the Verilated models of two coverage kernels (rtl_gen/tests).
if(TARGET nested_loops_rtl AND TARGET global_rom_rtl)
  navion_add_gtest(NAME rtl_gen_qor_cosim_test SOURCES qor_cosim_test.cpp
    LIBS nested_loops_csim nested_loops_rtl global_rom_csim global_rom_rtl navion_qor rtl_gen_test_support LABELS cosim)
  foreach(k nested_loops global_rom)
    get_target_property(v ${k}_rtl NAVION_RTL_VERILOG)
    string(REPLACE ".v" ".qor.json" q ${v})
    string(TOUPPER ${k} K)
    target_compile_definitions(rtl_gen_qor_cosim_test PRIVATE ${K}_QOR="${q}")
  endforeach()
endif()

# The FSM state profile (PROFILE): nested_loops again as nested_loops_prof, and
# profile_mix (a nest, a pipelined loop, a data-dependent loop), recorded into
# <n>.profile.json and read back through the report tool's summary.
set(kernels ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/kernels)
navion_add_hls_kernel(NAME nested_loops_prof TOP nested_loops SOURCES ${kernels}/nested_loops.cpp
  INCLUDES ${kernels} PROFILE)
navion_add_hls_kernel(NAME profile_mix TOP profile_mix SOURCES ${kernels}/profile_mix.cpp
  INCLUDES ${kernels} LIBS navion_hls_common PROFILE)
if(nested_loops_prof_RTL_AVAILABLE AND profile_mix_RTL_AVAILABLE)
  navion_add_gtest(NAME rtl_gen_qor_profile_test SOURCES qor_profile_test.cpp
    LIBS nested_loops_prof_csim nested_loops_prof_rtl profile_mix_csim profile_mix_rtl navion_qor rtl_gen_test_support
    LABELS cosim)
  foreach(k nested_loops_prof profile_mix)
    get_target_property(v ${k}_rtl NAVION_RTL_VERILOG)
    string(REPLACE ".v" ".qor.json" q ${v})
    string(TOUPPER ${k} K)
    target_compile_definitions(rtl_gen_qor_profile_test PRIVATE ${K}_QOR="${q}")
  endforeach()
  # The profile port keeps the module lint-clean.
  get_target_property(flist profile_mix_rtl NAVION_RTL_FILELIST)
  add_test(NAME rtl_gen_qor_profile_lint COMMAND verilator --lint-only -Wall -DNAVION_PROFILE -f ${flist})
  set_tests_properties(rtl_gen_qor_profile_lint PROPERTIES LABELS cosim)
endif()
