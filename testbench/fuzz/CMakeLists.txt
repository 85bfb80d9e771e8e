# libFuzzer targets for the CSV and YAML parsers (clang only). Each runs a bounded number
# of iterations as a unit test on a seed corpus generated in the build.
set(NAVION_FUZZ_RUNS 20000 CACHE STRING "Iterations of each fuzz test")
set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

add_executable(navion_fuzz_seeds make_seeds.cpp)
target_link_libraries(navion_fuzz_seeds PRIVATE navion_dataset)
set(_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_custom_command(OUTPUT ${_seeds}/stamp
  COMMAND navion_fuzz_seeds ${_seeds}/csv ${_seeds}/yaml
  COMMAND ${CMAKE_COMMAND} -E touch ${_seeds}/stamp
  DEPENDS navion_fuzz_seeds
  COMMENT "Fuzz seed corpus")
add_custom_target(navion_fuzz_corpus ALL DEPENDS ${_seeds}/stamp)

foreach(kind csv yaml)
  set(target navion_fuzz_${kind})
  # The parsers are compiled into the fuzzer so that libFuzzer sees their coverage.
  set(extra)
  if(kind STREQUAL "csv")
    set(extra ${CMAKE_CURRENT_SOURCE_DIR}/../eval/trajectory.cpp)
  endif()
  add_executable(${target} ${kind}_fuzz.cpp ${NAVION_DATASET_PARSER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/../dataset/types.cpp ${extra})
  target_include_directories(${target} PRIVATE ${NAVION_TESTBENCH_INCLUDE})
  target_compile_options(${target} PRIVATE ${_fuzz_flags})
  target_link_options(${target} PRIVATE ${_fuzz_flags})
  target_link_libraries(${target} PRIVATE navion_common Eigen3::Eigen opencv_core opencv_imgcodecs yaml-cpp)
  add_dependencies(${target} navion_fuzz_corpus)
  add_test(NAME ${target}
    COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}> -DRUNS=${NAVION_FUZZ_RUNS}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work_${kind} -DSEEDS=${_seeds}/${kind}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(${target} PROPERTIES LABELS unit TIMEOUT 300)
endforeach()
