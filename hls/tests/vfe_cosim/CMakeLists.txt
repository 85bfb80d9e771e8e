# Co-simulation of the VFE kernels: the RTL rtl_gen generates from
# hls/tops/*_top.cpp against the same tops compiled natively, bit-exact on
# every output, with cycles reported. Sized for CI (small frames, few
# features); label cosim.
if(NOT COMMAND navion_add_hls_kernel)
  include(${CMAKE_CURRENT_SOURCE_DIR}/../../../cmake/NavionHls.cmake)
endif()
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

set(TOPS ${CMAKE_CURRENT_SOURCE_DIR}/../../tops)
navion_add_hls_kernel(NAME vfe_ft_pyramid TOP navion_ft_pyramid_small_top
  SOURCES ${TOPS}/lk_track_top.cpp INCLUDES ${TOPS} LIBS navion_kernels)
navion_add_hls_kernel(NAME vfe_ft_track TOP navion_ft_track_small_top
  SOURCES ${TOPS}/lk_track_top.cpp INCLUDES ${TOPS} LIBS navion_kernels)
navion_add_hls_kernel(NAME vfe_ur TOP navion_ur_small_top
  SOURCES ${TOPS}/undistort_rectify_top.cpp INCLUDES ${TOPS} LIBS navion_kernels)
navion_add_hls_kernel(NAME vfe_sm TOP navion_sm_small_top
  SOURCES ${TOPS}/stereo_match_top.cpp INCLUDES ${TOPS} LIBS navion_kernels)
navion_add_hls_kernel(NAME vfe_gv_stereo TOP navion_gv_stereo_top
  SOURCES ${TOPS}/ransac_top.cpp INCLUDES ${TOPS} LIBS navion_kernels)
navion_add_hls_kernel(NAME vfe_gv_mono TOP navion_gv_mono_top
  SOURCES ${TOPS}/ransac_top.cpp INCLUDES ${TOPS} LIBS navion_kernels)
navion_add_hls_kernel(NAME vfe_fd_detect TOP navion_fd_detect_small_top
  SOURCES ${TOPS}/shi_tomasi_grid_top.cpp INCLUDES ${TOPS} LIBS navion_kernels)
navion_add_hls_kernel(NAME vfe_fd_select TOP navion_fd_select_small_top
  SOURCES ${TOPS}/shi_tomasi_grid_top.cpp INCLUDES ${TOPS} LIBS navion_kernels)
navion_add_hls_kernel(NAME vfe_fd_refine TOP navion_fd_refine_small_top
  SOURCES ${TOPS}/shi_tomasi_grid_top.cpp INCLUDES ${TOPS} LIBS navion_kernels)
if(NOT vfe_ft_track_RTL_AVAILABLE)
  return()
endif()

function(vfe_cosim test)
  cmake_parse_arguments(C "" "" "KERNELS;CSIM" ${ARGN})
  set(libs ${C_CSIM})
  foreach(k ${C_KERNELS})
    list(APPEND libs ${k}_rtl)
  endforeach()
  navion_add_gtest(NAME ${test} SOURCES ${test}.cpp
    LIBS ${libs} opencv_core opencv_imgproc LABELS cosim)
  target_include_directories(${test} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../kernels)
endfunction()

# Lint (verilator -Wall) and Yosys coarse synthesis of every generated module.
foreach(k vfe_ft_pyramid vfe_ft_track vfe_ur vfe_sm vfe_gv_stereo vfe_gv_mono vfe_fd_detect vfe_fd_select
          vfe_fd_refine)
  get_target_property(flist ${k}_rtl NAVION_RTL_FILELIST)
  add_test(NAME hls_vfe_verilog_${k}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../../../rtl_gen/tests/check_verilog.sh ${flist} ${k})
  set_tests_properties(hls_vfe_verilog_${k} PROPERTIES LABELS cosim TIMEOUT 300)
endforeach()

vfe_cosim(hls_vfe_cosim_ft_test KERNELS vfe_ft_pyramid vfe_ft_track CSIM vfe_ft_track_csim)
vfe_cosim(hls_vfe_cosim_ur_test KERNELS vfe_ur CSIM vfe_ur_csim navion_top_frame_compress)
vfe_cosim(hls_vfe_cosim_sm_test KERNELS vfe_sm CSIM vfe_sm_csim)
vfe_cosim(hls_vfe_cosim_gv_test KERNELS vfe_gv_stereo vfe_gv_mono CSIM vfe_gv_stereo_csim)
vfe_cosim(hls_vfe_cosim_fd_test KERNELS vfe_fd_detect vfe_fd_select vfe_fd_refine CSIM vfe_fd_detect_csim)

# Full-size RTL cycle figures (maximum configuration), built on demand only.
if(EXISTS ${PROJECT_SOURCE_DIR}/golden/vfe/CMakeLists.txt AND
   EXISTS ${PROJECT_SOURCE_DIR}/testbench/synth/CMakeLists.txt)
  set(full)
  foreach(spec "ft_pyramid;navion_ft_pyramid_top;lk_track" "ft_track;navion_ft_track_top;lk_track"
               "ur;navion_ur_top;undistort_rectify" "sm;navion_sm_top;stereo_match"
               "fd_detect;navion_fd_detect_top;shi_tomasi_grid" "fd_select;navion_fd_select_top;shi_tomasi_grid"
               "fd_refine;navion_fd_refine_top;shi_tomasi_grid"
               "fc;navion_frame_compress_top;frame_compress")
    list(GET spec 0 k)
    list(GET spec 1 top)
    list(GET spec 2 src)
    navion_add_hls_kernel(NAME vfe_full_${k} TOP ${top} SOURCES ${TOPS}/${src}_top.cpp INCLUDES ${TOPS}
      LIBS navion_kernels)
    set_target_properties(vfe_full_${k}_csim vfe_full_${k}_rtl PROPERTIES EXCLUDE_FROM_ALL TRUE)
    list(APPEND full vfe_full_${k}_rtl)
  endforeach()
  add_executable(hls_vfe_rtl_cycles EXCLUDE_FROM_ALL vfe_rtl_cycles.cpp)
  target_link_libraries(hls_vfe_rtl_cycles PRIVATE ${full} vfe_gv_stereo_rtl vfe_gv_mono_rtl
    navion_top_lk_track navion_top_frame_compress navion_top_undistort_rectify navion_top_stereo_match
    navion_top_shi_tomasi_grid navion_top_ransac navion_golden_vfe navion_synth opencv_core opencv_imgproc)
  target_include_directories(hls_vfe_rtl_cycles PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../kernels)
endif()
