# libFuzzer targets (clang only) for the CSV and YAML dataset parsers, the
# configuration loader and the evaluation (with its plot). Each runs as a unit
# test for a time budget with a different seed every run (run_fuzzer.cmake),
# on a seed corpus generated in the build (csv, yaml) and the stored corpus
# of probe cases (corpus/<kind>/). scripts/fuzz.sh runs them longer.
set(NAVION_FUZZ_SECONDS 15 CACHE STRING "Seconds each fuzz test runs")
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

set(_golden ${PROJECT_SOURCE_DIR}/golden)
set(_eval ${CMAKE_CURRENT_SOURCE_DIR}/../eval)
# The code under test is compiled into each fuzzer so that libFuzzer sees its coverage.
set(_src_csv ${NAVION_DATASET_PARSER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/../dataset/types.cpp
  ${_eval}/trajectory.cpp)
set(_src_yaml ${NAVION_DATASET_PARSER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/../dataset/types.cpp)
set(_src_config ${_golden}/common/src/yaml_params.cpp ${_golden}/vio/src/config.cpp
  ${_golden}/vio/src/config_reference.cpp ${_golden}/vfe/src/params.cpp
  ${_golden}/be/src/params.cpp ${_golden}/ife/src/params.cpp)
set(_src_eval ${NAVION_DATASET_PARSER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/../dataset/types.cpp
  ${_eval}/trajectory.cpp ${_eval}/align.cpp ${_eval}/metrics.cpp ${_eval}/plot.cpp
  ${_golden}/common/src/atomic_file.cpp)
set(_stored ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(_corpus_csv "${_seeds}/csv")
set(_corpus_yaml "${_seeds}/yaml")
set(_corpus_config "${_stored}/config")
set(_corpus_eval "${_stored}/eval")

foreach(kind csv yaml config eval)
  set(target navion_fuzz_${kind})
  add_executable(${target} ${kind}_fuzz.cpp ${_src_${kind}})
  target_include_directories(${target} PRIVATE ${NAVION_TESTBENCH_INCLUDE}
    ${_golden}/common/include ${_golden}/vio/include ${_golden}/vfe/include
    ${_golden}/be/include ${_golden}/ife/include)
  target_compile_options(${target} PRIVATE ${_fuzz_flags})
  target_link_options(${target} PRIVATE ${_fuzz_flags})
  target_link_libraries(${target} PRIVATE navion_common Eigen3::Eigen opencv_core opencv_imgproc
    opencv_imgcodecs yaml-cpp nlohmann_json::nlohmann_json)
  add_dependencies(${target} navion_fuzz_corpus)
  add_test(NAME ${target}
    COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}> -DSECONDS=${NAVION_FUZZ_SECONDS}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work_${kind} "-DSEEDS=${_corpus_${kind}}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(${target} PROPERTIES LABELS unit TIMEOUT 120)
endforeach()
