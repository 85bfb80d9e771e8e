# FD: the Shi-Tomasi score (navion/fd/fd_score.h) and grid detection split
# as the chip schedules it: candidate detection (fd_detect.h), feature
# selection (fd_select.h), subpixel refinement (fd_refine.h). Full size
# (the chip's, fd_config.h) and the small co-simulation size of each top;
# the standalone score top at one 752 x 480 frame.
add_library(navion_fd INTERFACE)
target_include_directories(navion_fd INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_fd INTERFACE navion_hls_common)

set(_t ${CMAKE_CURRENT_SOURCE_DIR}/tops)
foreach(k fd_detect fd_select fd_refine)
  navion_add_hls_kernel(NAME ${k} TOP navion_${k}_top SOURCES ${_t}/${k}_top.cpp LIBS navion_fd)
  navion_add_hls_kernel(NAME ${k}_small TOP navion_${k}_small_top SOURCES ${_t}/${k}_small_top.cpp LIBS navion_fd)
  # The full-size models: built for NAVION_RTL_STAGES (navion's fd=rtl) or on
  # request.
  if(TARGET ${k}_rtl)
    set_target_properties(${k}_rtl PROPERTIES EXCLUDE_FROM_ALL TRUE)
  endif()
endforeach()
navion_add_hls_kernel(NAME fd_score TOP navion_shi_tomasi_top SOURCES ${_t}/fd_score_top.cpp LIBS navion_fd)

add_subdirectory(tests)
