cmake_minimum_required(VERSION 3.25)
# C is enabled because LLVM's CMake package needs it (check_source_compiles).
project(navion VERSION 0.1 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(NAVION_TYPES_ONLY "Build only the fixed-point type library and its tests (second-compiler build)" OFF)
option(NAVION_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NAVION_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(cmake/NavionWarnings.cmake)
include(cmake/NavionTesting.cmake)

if(NAVION_SANITIZE)
  # -O1 with line tables: the sanitizers' usual setting, a quarter less
  # compile time than RelWithDebInfo's -O2 -g, with file:line in reports.
  if(CMAKE_BUILD_TYPE STREQUAL "RelWithDebInfo")
    set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O1 -gline-tables-only -DNDEBUG")
    set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -gline-tables-only -DNDEBUG")
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

enable_testing()

add_subdirectory(hls)

if(NOT NAVION_TYPES_ONLY)
  add_subdirectory(rtl_gen)
  add_subdirectory(golden)
  add_subdirectory(testbench)
  add_subdirectory(scripts/tests)
endif()
