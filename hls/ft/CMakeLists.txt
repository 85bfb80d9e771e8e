# FT: the compressed pyramid of a frame (navion/ft/ft_pyramid.h) and
# pyramidal LK tracking over it (ft_track.h, ft_solve.h). Full size (the
# chip's, ft_config.h) and the small co-simulation size of each top.
add_library(navion_ft INTERFACE)
target_include_directories(navion_ft INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_ft INTERFACE navion_fc navion_fd)

set(_t ${CMAKE_CURRENT_SOURCE_DIR}/tops)
foreach(k ft_pyramid ft_track)
  navion_add_hls_kernel(NAME ${k} TOP navion_${k}_top SOURCES ${_t}/${k}_top.cpp LIBS navion_ft)
  navion_add_hls_kernel(NAME ${k}_small TOP navion_${k}_small_top SOURCES ${_t}/${k}_small_top.cpp LIBS navion_ft)
  # The full-size models: built for NAVION_RTL_STAGES (navion's ft=rtl) or on
  # request.
  if(TARGET ${k}_rtl)
    set_target_properties(${k}_rtl PROPERTIES EXCLUDE_FROM_ALL TRUE)
  endif()
endforeach()

add_subdirectory(tests)
