# Warnings for every target of the project (not for third-party headers,
# which are included as SYSTEM by their imported targets).
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # _BitInt is a C23 feature that clang accepts in C++ as an extension.
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-bit-int-extension>)
  # NAVION_INDEPENDENT is clang's vectorize(assume_safety): meant for
  # rtl_gen's scheduler; the host vectorizer declining such a loop is no
  # fault of the source.
  add_compile_options(-Wno-pass-failed)
endif()

# A warning fails the build. Third-party code is not affected: Verilator's
# runtime (navion_verilated, navion_verilated_fst) is compiled with -w, which
# silences every warning before -Werror could promote it, and the Verilated
# models are compiled by Verilator's own makefile with its own flags.
option(NAVION_WERROR "Treat compiler warnings in the project's own code as errors" ON)
if(NAVION_WERROR)
  add_compile_options(-Werror)
endif()
