# navion_add_gtest(NAME <target> SOURCES <files...> [LIBS <libs...>] LABELS <label...>
#                  [TIMEOUT <s>])
# One GoogleTest binary per test file, discovered test by test and labelled
# with one of unit, cosim, e2e, bench.
find_package(GTest REQUIRED)
include(GoogleTest)

set(NAVION_TEST_LABELS unit cosim e2e bench)

function(navion_add_gtest)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LABELS)
    message(FATAL_ERROR "navion_add_gtest(${T_NAME}): LABELS is required")
  endif()
  foreach(l ${T_LABELS})
    if(NOT l IN_LIST NAVION_TEST_LABELS)
      message(FATAL_ERROR "navion_add_gtest(${T_NAME}): unknown label '${l}'")
    endif()
  endforeach()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  # The sanitizer build runs the unit label only (scripts/test.sh): a binary
  # with no unit test is left out of its default build and its tests are not
  # registered there.
  set(_navion_skip OFF)
  if(NAVION_SANITIZE AND NOT "unit" IN_LIST T_LABELS)
    set(_navion_skip ON)
  endif()
  if(_navion_skip)
    add_executable(${T_NAME} EXCLUDE_FROM_ALL ${T_SOURCES})
  else()
    add_executable(${T_NAME} ${T_SOURCES})
  endif()
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  # navion/test/temp_file.h: scratch file names that tests running in
  # parallel processes never share.
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/golden/common/tests/include)
  if(_navion_skip)
    return()
  endif()
  gtest_discover_tests(${T_NAME}
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()

# navion_add_benchmark(NAME <target> SOURCES <files...> [LIBS <libs...>] [ARGS <args...>])
# A Google Benchmark program, registered as one CTest test labelled bench.
# Benchmarks report figures; they never pass or fail on time.
function(navion_add_benchmark)
  if(NOT NAVION_BUILD_BENCH)
    return()
  endif()
  cmake_parse_arguments(B "" "NAME" "SOURCES;LIBS;ARGS" ${ARGN})
  find_package(benchmark REQUIRED)
  add_executable(${B_NAME} ${B_SOURCES})
  target_link_libraries(${B_NAME} PRIVATE ${B_LIBS} benchmark::benchmark)
  add_test(NAME ${B_NAME} COMMAND ${B_NAME} ${B_ARGS})
  set_tests_properties(${B_NAME} PROPERTIES LABELS bench)
endfunction()
