# The register map's table (unit), the configuration port's C simulation
# against a reference model of the map (unit), and its RTL against its C
# simulation over a sequence of accesses, bit-exact, with cycles (cosim).
# The point geometry's C simulation against golden, bit-identical (unit),
# and its RTL against its C simulation, bit-exact, with cycles (cosim).
navion_add_gtest(NAME chip_regmap_test SOURCES chip_regmap_test.cpp LIBS navion_chip LABELS unit)
navion_add_gtest(NAME chip_config_csim_test SOURCES chip_config_csim_test.cpp
  LIBS chip_config_csim LABELS unit)
navion_add_gtest(NAME chip_geometry_csim_test SOURCES chip_geometry_csim_test.cpp
  LIBS chip_geometry_csim navion_golden_vfe LABELS unit)
if(chip_config_RTL_AVAILABLE)
  navion_add_gtest(NAME chip_config_cosim_test SOURCES chip_config_cosim_test.cpp
    LIBS chip_config_csim chip_config_rtl LABELS cosim)
  navion_verilog_check(chip_config)
endif()
if(chip_geometry_RTL_AVAILABLE)
  navion_add_gtest(NAME chip_geometry_cosim_test SOURCES chip_geometry_cosim_test.cpp
    LIBS chip_geometry_csim chip_geometry_rtl LABELS cosim)
  navion_verilog_check(chip_geometry)
endif()
# The back end's control: its landmark table against a reference model of
# golden's bookkeeping, its reset prior against golden's (unit).
navion_add_gtest(NAME chip_be_landmarks_test SOURCES chip_be_landmarks_test.cpp
  LIBS navion_chip navion_be LABELS unit)
navion_add_gtest(NAME chip_be_prior_test SOURCES chip_be_prior_test.cpp
  LIBS navion_chip navion_be navion_fc navion_ft navion_fd navion_ur navion_sm navion_gv
  navion_golden_be LABELS unit)
# The front end's RTL against its C simulation on five frames of a synthetic
# stereo sequence, word for word (bench: -DNAVION_CHIP_VFE_RTL=ON, minutes).
if(chip_vfe_RTL_AVAILABLE)
  navion_add_gtest(NAME chip_vfe_cosim_test SOURCES chip_vfe_cosim_test.cpp
    LIBS chip_vfe_csim chip_vfe_rtl LABELS bench TIMEOUT 3600)
endif()
