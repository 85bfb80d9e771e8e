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
