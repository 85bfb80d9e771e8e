# UR: undistortion and rectification of a compressed frame through a remap
# grid (navion/ur/ur_remap.h). Full size (the chip's, ur_config.h) and the
# small co-simulation size. navion_ur_grid: the host-side conversion of
# golden's remap tables into the kernel's grid (navion/ur/ur_grid.h), for
# navion's ur stage and the tests.
add_library(navion_ur INTERFACE)
target_include_directories(navion_ur INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_ur INTERFACE navion_fc)
add_library(navion_ur_grid INTERFACE)
target_link_libraries(navion_ur_grid INTERFACE navion_ur navion_golden_vfe)

set(_t ${CMAKE_CURRENT_SOURCE_DIR}/tops)
navion_add_hls_kernel(NAME ur_remap TOP navion_ur_top SOURCES ${_t}/ur_remap_top.cpp LIBS navion_ur)
navion_add_hls_kernel(NAME ur_remap_small TOP navion_ur_small_top SOURCES ${_t}/ur_remap_small_top.cpp
  LIBS navion_ur)
navion_add_hls_kernel(NAME ur_remap_fc_small TOP navion_ur_fc_small_top
  SOURCES ${_t}/ur_remap_fc_small_top.cpp LIBS navion_ur)
# The full-size model: built for NAVION_RTL_STAGES (navion's ur=rtl) or on
# request.
if(TARGET ur_remap_rtl)
  set_target_properties(ur_remap_rtl PROPERTIES EXCLUDE_FROM_ALL TRUE)
endif()

add_subdirectory(tests)
