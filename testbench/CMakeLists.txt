# Testbench: dataset I/O (EuRoC ASL), synthetic sequence generator, trajectory
# evaluation, the chip's register writes (chip/), the `navion` command-line
# program, and their tests.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d video)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

set(NAVION_TESTBENCH_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_subdirectory(dataset)
add_subdirectory(synth)
add_subdirectory(eval)
add_subdirectory(oracle)
add_subdirectory(run)
add_subdirectory(chip)
include(cli/navion_cli.cmake)
# After the CLI: their tests need the stages' NAVION_STAGES_RTL_* results.
add_subdirectory(cyclemodel)
add_subdirectory(sweep)
add_subdirectory(tests)
add_subdirectory(bench)
# The fuzzers are built with ASan + UBSan of their own (-fsanitize=fuzzer,
# address,undefined): the sanitizer build does not build and run them again.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND NOT NAVION_SANITIZE)
  add_subdirectory(fuzz)
endif()
