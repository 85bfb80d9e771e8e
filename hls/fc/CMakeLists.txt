# FC: frame compression of 8-bit frames into 4x4 blocks of 26-bit words
# (navion/fc/fc_compress.h, format in navion/fc/fc_format.h) and back
# (navion/fc/fc_decompress.h); the tops at one 752 x 480 frame.
add_library(navion_fc INTERFACE)
target_include_directories(navion_fc INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_fc INTERFACE navion_hls_common)

set(_t ${CMAKE_CURRENT_SOURCE_DIR}/tops)
navion_add_hls_kernel(NAME fc_compress TOP navion_frame_compress_top SOURCES ${_t}/fc_compress_top.cpp LIBS navion_fc)
navion_add_hls_kernel(NAME fc_decompress TOP navion_frame_decompress_top SOURCES ${_t}/fc_decompress_top.cpp
  LIBS navion_fc)
# fc_compress_rtl is what the fc cosim test and navion's fc=rtl run; outside
# the cosim tests it is only built for NAVION_RTL_STAGES.

add_subdirectory(tests)
