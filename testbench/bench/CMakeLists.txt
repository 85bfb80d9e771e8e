# Generator speed (stereo frames/s), label bench.
navion_add_benchmark(NAME navion_synth_bench
  SOURCES synth_bench.cpp
  LIBS navion_synth opencv_imgcodecs
  ARGS --benchmark_min_time=2)

# The full golden pipeline over generated sequences (frames/s, ms per keyframe).
navion_add_benchmark(NAME golden_vio_bench SOURCES vio_bench.cpp LIBS navion_run navion_synth)

# The VFE kernels in C simulation on rendered frames, label bench.
navion_add_benchmark(NAME hls_vfe_bench SOURCES vfe_bench.cpp
  LIBS ft_pyramid_csim ft_track_csim fc_compress_csim fc_decompress_csim ur_remap_csim navion_ur_grid sm_match_csim
       fd_detect_csim fd_select_csim fd_refine_csim gv_stereo_csim gv_mono_csim navion_golden_vfe navion_synth
       navion_test_common
  ARGS --benchmark_min_time=0.5)

# Full-size RTL cycle figures of the VFE (maximum configuration), built on
# demand only (its models are the ones of navion's --stage X=rtl).
if(TARGET ft_pyramid_rtl)
  add_executable(hls_vfe_rtl_cycles EXCLUDE_FROM_ALL vfe_rtl_cycles.cpp)
  target_link_libraries(hls_vfe_rtl_cycles PRIVATE ft_pyramid_rtl ft_track_rtl ur_remap_rtl sm_match_rtl
    fd_detect_rtl fd_select_rtl fd_refine_rtl fc_compress_rtl gv_stereo_rtl gv_mono_rtl
    ft_pyramid_csim ft_track_csim fc_compress_csim fc_decompress_csim ur_remap_csim navion_ur_grid sm_match_csim
    fd_detect_csim fd_select_csim fd_refine_csim gv_stereo_csim gv_mono_csim navion_golden_vfe navion_synth
    navion_test_common)
endif()
