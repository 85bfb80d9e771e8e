# SM: stereo matching of features along rectified rows of compressed frames
# (navion/sm/sm_match.h). Full size (the chip's, sm_config.h) and the small
# co-simulation size.
add_library(navion_sm INTERFACE)
target_include_directories(navion_sm INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_sm INTERFACE navion_fc)

set(_t ${CMAKE_CURRENT_SOURCE_DIR}/tops)
navion_add_hls_kernel(NAME sm_match TOP navion_sm_top SOURCES ${_t}/sm_match_top.cpp LIBS navion_sm)
navion_add_hls_kernel(NAME sm_match_small TOP navion_sm_small_top SOURCES ${_t}/sm_match_small_top.cpp
  LIBS navion_sm)
# The full-size model: built for NAVION_RTL_STAGES (navion's sm=rtl) or on
# request.
if(TARGET sm_match_rtl)
  set_target_properties(sm_match_rtl PROPERTIES EXCLUDE_FROM_ALL TRUE)
endif()

add_subdirectory(tests)
