# rtl_gen's command line and kernel sources fuzzed from outside the process
# (cli_fuzz.cpp): a unit test for NAVION_FUZZ_SECONDS (15 by default) with a
# new printed seed every run; NAVION_FUZZ_SEED=<seed> reproduces a run.
add_executable(rtl_gen_cli_fuzz cli_fuzz.cpp)
add_dependencies(rtl_gen_cli_fuzz rtl_gen)
if(NOT DEFINED NAVION_FUZZ_SECONDS)
  set(NAVION_FUZZ_SECONDS 15)
endif()
add_test(NAME rtl_gen_cli_fuzz
  COMMAND rtl_gen_cli_fuzz $<TARGET_FILE:rtl_gen> ${RTL_GEN_SCRATCH} ${NAVION_FUZZ_SECONDS})
set_tests_properties(rtl_gen_cli_fuzz PROPERTIES LABELS unit TIMEOUT 300)
