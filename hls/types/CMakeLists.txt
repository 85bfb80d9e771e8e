# Fixed-point types (navion/types/*.h): storage, rounding, saturation and
# bit growth of every kernel's arithmetic.
add_library(navion_types INTERFACE)
target_include_directories(navion_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(navion_types INTERFACE cxx_std_20)

add_subdirectory(tests)
