# GV: geometric verification by RANSAC, stereo 1-point (navion/gv/gv_stereo.h)
# and mono 2-point (gv_mono.h). The tops are at the chip's size (gv_config.h),
# which the co-simulation runs too.
add_library(navion_gv INTERFACE)
target_include_directories(navion_gv INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_gv INTERFACE navion_hls_common)

set(_t ${CMAKE_CURRENT_SOURCE_DIR}/tops)
navion_add_hls_kernel(NAME gv_stereo TOP navion_gv_stereo_top SOURCES ${_t}/gv_stereo_top.cpp LIBS navion_gv)
navion_add_hls_kernel(NAME gv_mono TOP navion_gv_mono_top SOURCES ${_t}/gv_mono_top.cpp LIBS navion_gv)

add_subdirectory(tests)
