# Generator speed (stereo frames/s), label bench.
navion_add_benchmark(NAME navion_synth_bench
  SOURCES synth_bench.cpp
  LIBS navion_synth opencv_imgcodecs
  ARGS --benchmark_min_time=2)

# The full golden pipeline over generated sequences (frames/s, ms per keyframe).
navion_add_benchmark(NAME golden_vio_bench SOURCES vio_bench.cpp LIBS navion_run navion_synth)
