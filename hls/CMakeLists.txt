# One package per chip block. types and common first (every block uses
# them), then the blocks; a block links the packages it includes (ft, ur and
# sm read frame compression's block format; ft's solver the FD score; be the
# IFE's preintegration). golden/ and testbench/ are added after hls/: the
# tests name their targets, which CMake resolves at generation.
add_subdirectory(types)
if(NOT NAVION_TYPES_ONLY)
  include(${PROJECT_SOURCE_DIR}/cmake/NavionHls.cmake)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc)
  find_package(nlohmann_json REQUIRED)
  add_subdirectory(common)
  foreach(blk fc ft fd ur sm gv ife be)
    add_subdirectory(${blk})
  endforeach()
  # The chip level: register map and configuration port.
  add_subdirectory(chip)
endif()
