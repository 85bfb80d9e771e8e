# Runs a libFuzzer target for a time budget (SECONDS) on a fresh working corpus
# (new inputs go to WORK; SEEDS, the generated and the stored corpus, are read
# only). The seed differs on every run unless NAVION_FUZZ_SEED is set; it is
# printed so that a failure reproduces with
#   NAVION_FUZZ_SEED=<seed> ctest -R <fuzz test> --output-on-failure
# and the failing input is kept as WORK/crash-* (the fuzzer runs it alone with
# `<fuzzer> WORK/crash-...`). Fails if the fuzzer reports a crash, a leak or a hang.
if(DEFINED ENV{NAVION_FUZZ_SEED})
  set(seed $ENV{NAVION_FUZZ_SEED})
else()
  string(RANDOM LENGTH 9 ALPHABET 123456789 seed)
endif()
if(DEFINED ENV{NAVION_FUZZ_SECONDS})
  set(SECONDS $ENV{NAVION_FUZZ_SECONDS})
endif()
message(STATUS "fuzz seed ${seed}, ${SECONDS} s: NAVION_FUZZ_SEED=${seed} reproduces")
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
separate_arguments(seed_dirs UNIX_COMMAND "${SEEDS}")
execute_process(
  COMMAND ${FUZZER} -max_total_time=${SECONDS} -seed=${seed} -max_len=4096 -timeout=20
          -rss_limit_mb=2048 -artifact_prefix=${WORK}/ -print_final_stats=1 ${WORK} ${seed_dirs}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${FUZZER} exited with ${rc} (seed ${seed}; failing input in ${WORK})")
endif()
