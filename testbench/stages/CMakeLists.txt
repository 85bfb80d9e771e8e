# VFE stage implementations for `navion run --stage` (golden | csim | rtl):
# adapters between golden/vfe's stage interfaces and the kernels' tops.
#
# RTL: gv's models (gv_stereo / gv_mono, full size) are the ones the
# cosim tests build anyway and are linked whenever they exist. The full-size
# models of ft, fd, ur, sm and fc (hls/<blk>/CMakeLists.txt) are
# linked with NAVION_RTL_STAGES, ON by default where Verilator models are
# built (clang, no sanitizers): the seven models add about 65 s of CPU time
# to the build (rtl_gen, Verilator, compile; measured on the 2-core machine,
# docs/kernels/vfe_stages.md).
set(_navion_rtl_default OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND NOT NAVION_SANITIZE AND NOT NAVION_TYPES_ONLY)
  set(_navion_rtl_default ON)
endif()
option(NAVION_RTL_STAGES
  "Link the full-size Verilated VFE models (ft, fd, ur, sm, fc) into navion for --stage X=rtl"
  ${_navion_rtl_default})

add_library(navion_stages
  src/registry.cpp
  src/rtl_absent.cpp
  src/fc_golden.cpp
  src/fc_csim.cpp
  src/ft_csim.cpp
  src/fd_csim.cpp
  src/ur_csim.cpp
  src/sm_csim.cpp
  src/gv_csim.cpp
  src/convert.cpp
  src/ife_csim.cpp
  src/be_csim.cpp)
target_include_directories(navion_stages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(navion_stages PUBLIC navion_golden_vio navion_golden_vfe navion_oracle
  PRIVATE ft_pyramid_csim ft_track_csim fc_compress_csim fc_decompress_csim ur_remap_csim navion_ur_grid
          sm_match_csim fd_detect_csim fd_select_csim fd_refine_csim gv_stereo_csim gv_mono_csim opencv_core
          ife_preintegrate_csim navion_be_tops)
target_compile_features(navion_stages PUBLIC cxx_std_20)

set(NAVION_STAGES_RTL_GV OFF)
set(NAVION_STAGES_RTL_FULL OFF)
if(TARGET gv_stereo_rtl AND TARGET gv_mono_rtl)
  target_sources(navion_stages PRIVATE src/gv_rtl.cpp)
  target_link_libraries(navion_stages PRIVATE gv_stereo_rtl gv_mono_rtl)
  target_compile_definitions(navion_stages PRIVATE NAVION_STAGES_RTL_GV=1)
  set(NAVION_STAGES_RTL_GV ON)
endif()
if(NAVION_RTL_STAGES)
  set(_full ft_pyramid_rtl ft_track_rtl fd_detect_rtl fd_select_rtl fd_refine_rtl ur_remap_rtl sm_match_rtl
            fc_compress_rtl)
  set(_have ON)
  foreach(t ${_full})
    if(NOT TARGET ${t})
      set(_have OFF)
    endif()
  endforeach()
  if(_have)
    target_sources(navion_stages PRIVATE src/ft_rtl.cpp src/fd_rtl.cpp src/ur_rtl.cpp
      src/sm_rtl.cpp src/fc_rtl.cpp)
    target_link_libraries(navion_stages PRIVATE ${_full})
    target_compile_definitions(navion_stages PRIVATE NAVION_STAGES_RTL_FULL=1)
    set(NAVION_STAGES_RTL_FULL ON)
  else()
    message(WARNING "NAVION_RTL_STAGES=ON but the full-size VFE models are not available "
                    "(clang without NAVION_SANITIZE is needed): rtl stages ft, fd, ur, sm, fc are off")
  endif()
endif()
# ife=rtl: the IFE top's Verilated model (ife_preintegrate_rtl of hls/ife,
# built for its cosim test), linked with NAVION_RTL_STAGES.
set(NAVION_STAGES_RTL_IFE OFF)
if(NAVION_RTL_STAGES AND TARGET ife_preintegrate_rtl)
  target_sources(navion_stages PRIVATE src/ife_rtl.cpp)
  target_link_libraries(navion_stages PRIVATE ife_preintegrate_rtl)
  target_compile_definitions(navion_stages PRIVATE NAVION_STAGES_RTL_IFE=1)
  set(NAVION_STAGES_RTL_IFE ON)
endif()
# be=rtl: the BE tops' Verilated models of hls/be (linearization and
# marginalization with -DNAVION_BE_WINDOW_RTL=ON; step, retract, predict
# whenever models are built), linked when all five exist; with
# -DNAVION_BE_RTL_MODULE=ON the one model of the back end as one module
# (be_module_rtl, navion_be_module_top) runs every phase instead.
option(NAVION_BE_RTL_MODULE "be=rtl runs the back end as one module (be_module_rtl) instead of its five tops" OFF)
set(NAVION_STAGES_RTL_BE OFF)
set(_be_models be_linearize_rtl be_step_rtl be_retract_rtl be_marginalize_rtl be_predict_rtl)
if(NAVION_BE_RTL_MODULE)
  set(_be_models be_module_rtl)
endif()
set(_have_be ON)
foreach(t ${_be_models})
  if(NOT TARGET ${t})
    set(_have_be OFF)
  endif()
endforeach()
if(_have_be)
  target_sources(navion_stages PRIVATE src/be_rtl.cpp)
  target_link_libraries(navion_stages PRIVATE ${_be_models})
  target_compile_definitions(navion_stages PRIVATE NAVION_STAGES_RTL_BE=1)
  if(NAVION_BE_RTL_MODULE)
    target_compile_definitions(navion_stages PRIVATE NAVION_STAGES_RTL_BE_MODULE=1)
  endif()
  set(NAVION_STAGES_RTL_BE ON)
endif()
set(NAVION_STAGES_RTL_BE ${NAVION_STAGES_RTL_BE} PARENT_SCOPE)
set(NAVION_STAGES_RTL_IFE ${NAVION_STAGES_RTL_IFE} PARENT_SCOPE)
set(NAVION_STAGES_RTL_GV ${NAVION_STAGES_RTL_GV} PARENT_SCOPE)
set(NAVION_STAGES_RTL_FULL ${NAVION_STAGES_RTL_FULL} PARENT_SCOPE)
