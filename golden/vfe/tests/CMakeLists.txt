# One GoogleTest binary per file; OpenCV's own implementations are the
# independent references.
set(VFE_TEST_LIBS navion_golden_vfe opencv_core opencv_imgproc opencv_calib3d opencv_video)
foreach(t params lk_tracker shi_tomasi rectify stereo_match ransac frontend)
  navion_add_gtest(NAME golden_vfe_${t}_test SOURCES ${t}_test.cpp LIBS ${VFE_TEST_LIBS} LABELS unit)
  target_compile_definitions(golden_vfe_${t}_test PRIVATE NAVION_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../config")
endforeach()
