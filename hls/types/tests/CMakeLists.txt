# Tests of the fixed-point types. They build with clang (storage _BitInt)
# and with g++ (emulated storage); the emulation is also tested under clang
# by the *_emulated variants.
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)

# The sweeps instantiate every format x mode pair; -O1 -g0 keeps their
# compile time down and they still run in seconds.
set(NAVION_TYPE_TESTS conversion arith integer double wide_random api shift bits range normalize fill
  read)
foreach(t ${NAVION_TYPE_TESTS})
  navion_add_gtest(NAME types_${t}_test SOURCES ${t}_test.cpp
    LIBS navion_types ${GMPXX_LIBRARY} ${GMP_LIBRARY} LABELS unit)
  target_compile_options(types_${t}_test PRIVATE -O1 -g0)
  # The emulated storage under clang too (g++ builds test it in full); the
  # exhaustive sweeps are left to the g++ build to keep compile time down,
  # and the sanitizer build leaves the variants to the other two.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND NOT NAVION_SANITIZE AND
     t MATCHES "^(integer|wide_random|api|shift|bits|range|normalize|fill|read)$")
    navion_add_gtest(NAME types_${t}_emulated_test SOURCES ${t}_test.cpp
      LIBS navion_types ${GMPXX_LIBRARY} ${GMP_LIBRARY} LABELS unit)
    target_compile_definitions(types_${t}_emulated_test PRIVATE NAVION_TYPES_EMULATE)
    target_compile_options(types_${t}_emulated_test PRIVATE -O1 -g0)
  endif()
endforeach()

# The widths in the LLVM IR clang makes of kernel-like code are the
# declared ones.
find_program(NAVION_CLANG_FOR_IR NAMES clang++-16)
find_program(NAVION_OPT_FOR_IR NAMES opt-16 HINTS /usr/lib/llvm-16/bin)
if(NAVION_CLANG_FOR_IR AND NAVION_OPT_FOR_IR)
  navion_add_gtest(NAME types_ir_width_test SOURCES ir_width_test.cpp LIBS navion_types LABELS unit)
  target_compile_definitions(types_ir_width_test PRIVATE
    NAVION_CLANG="${NAVION_CLANG_FOR_IR}"
    NAVION_OPT="${NAVION_OPT_FOR_IR}"
    NAVION_TYPES_INCLUDE="${PROJECT_SOURCE_DIR}/hls/types/include"
    NAVION_IR_KERNEL="${CMAKE_CURRENT_SOURCE_DIR}/ir_width_kernel.cpp")
  # Compile-time checks: snippets that must not compile, and ones that must.
  navion_add_gtest(NAME types_static_check_test SOURCES static_check_test.cpp LABELS unit)
  target_compile_definitions(types_static_check_test PRIVATE
    NAVION_CLANG="${NAVION_CLANG_FOR_IR}"
    NAVION_TYPES_INCLUDE="${PROJECT_SOURCE_DIR}/hls/types/include"
    NAVION_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}")
endif()

navion_add_benchmark(NAME types_mac_bench SOURCES mac_bench.cpp LIBS navion_types)
if(TARGET types_mac_bench AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  navion_add_benchmark(NAME types_mac_emulated_bench SOURCES mac_bench.cpp LIBS navion_types)
  target_compile_definitions(types_mac_emulated_bench PRIVATE NAVION_TYPES_EMULATE)
endif()
