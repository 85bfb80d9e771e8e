# IFE: preintegration of IMU samples between keyframes
# (navion/ife/ife_preintegrate.h, on the SO(3) and small-matrix helpers of
# ife_so3.h and ife_math.h). The top at the chip's size (ife_config.h).
add_library(navion_ife INTERFACE)
target_include_directories(navion_ife INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_ife INTERFACE navion_hls_common)

navion_add_hls_kernel(NAME ife_preintegrate TOP navion_ife_preintegrate_top
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tops/ife_preintegrate_top.cpp LIBS navion_ife)

add_subdirectory(tests)
