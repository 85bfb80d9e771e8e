# The chip level: the register map (navion/chip/chip_registers.def, the one
# table; chip_regmap.h its constants), the configuration-port kernel over
# it (chip_config.h, top navion_chip_config_top) and the front end's point
# geometry in binary64 (chip_geometry.h, top navion_chip_geometry_top). The
# host side (encoder, docs/chip/register_map.md) is testbench/chip.
add_library(navion_chip INTERFACE)
target_include_directories(navion_chip INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(navion_chip INTERFACE navion_hls_common)

navion_add_hls_kernel(NAME chip_config TOP navion_chip_config_top
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tops/chip_config_top.cpp LIBS navion_chip)

# The geometry is scalar binary64 (one point's chain of dependent
# operations at a time): a few units serve it (rtl_gen --fp64-units).
set(NAVION_CHIP_GEOMETRY_FP64_UNITS "add=2,mul=2,div=1,sqrt=1" CACHE STRING
  "rtl_gen --fp64-units of navion_chip_geometry_top and of the front end (empty: no limit)")
set(_geom_units)
if(NAVION_CHIP_GEOMETRY_FP64_UNITS)
  set(_geom_units --fp64-units ${NAVION_CHIP_GEOMETRY_FP64_UNITS})
endif()

# The chip's vision front end (navion/chip/chip_vfe.h): the control of the
# VFE around the blocks' kernels, each a sub-module, on the memories of the
# chip. Its RTL (rtl_gen about a minute, Verilator and the model's compile
# several more) only with -DNAVION_CHIP_VFE_RTL=ON, with its cosim test
# (bench).
option(NAVION_CHIP_VFE_RTL "Build the chip's vision front end alone through rtl_gen and Verilator (chip_vfe_rtl, chip_vfe_cosim_test)" OFF)
set(_vfe_rtl NO_RTL)
if(NAVION_CHIP_VFE_RTL)
  set(_vfe_rtl)
endif()
navion_add_hls_kernel(NAME chip_vfe TOP navion_chip_vfe_top ${_vfe_rtl}
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tops/chip_vfe_top.cpp
  LIBS navion_chip navion_fc navion_ft navion_fd navion_ur navion_sm navion_gv
  RTL_GEN_ARGS ${_geom_units})

# The whole chip (navion/chip/chip_top.h): the front end, the IMU front end
# (chip_ife.h) and the back end's control (chip_be.h) around the blocks'
# kernels, on the chip's memories. Its RTL (rtl_gen about two minutes, the
# Verilated model's compile tens of minutes; with waveforms, `navion run
# --chip rtl --trace`) only with -DNAVION_CHIP_RTL=ON. Every block runs on
# its own gated clock (rtl_gen --clock-gate): idle blocks do not switch, and
# the Verilated model evaluates only the blocks at work.
option(NAVION_CHIP_RTL "Build the whole chip (navion_chip_top) through rtl_gen and Verilator (chip_top_rtl, navion run --chip rtl)" OFF)
set(_top_rtl NO_RTL)
if(NAVION_CHIP_RTL)
  set(_top_rtl TRACE)
endif()
navion_add_hls_kernel(NAME chip_top TOP navion_chip_top ${_top_rtl}
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tops/chip_top.cpp
  LIBS navion_chip navion_fc navion_ft navion_fd navion_ur navion_sm navion_gv navion_ife
  navion_be
  RTL_GEN_ARGS ${_geom_units} --clock-gate)

navion_add_hls_kernel(NAME chip_geometry TOP navion_chip_geometry_top
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tops/chip_geometry_top.cpp LIBS navion_chip
  RTL_GEN_ARGS ${_geom_units})

add_subdirectory(tests)
