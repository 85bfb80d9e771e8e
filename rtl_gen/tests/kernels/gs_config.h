// A configuration held in a global, as the chip's back end holds its
// camera and parameters (cosim/cosim_global_struct_test.cpp): a camera
// copied whole from a pointer parameter, parameters with a nested struct of
// doubles and ints decoded from register words, both handed by reference to
// a sub-module that reads every field.
#pragma once

#include <cstdint>

struct gc_camera {
  double R[9];
  double t[3];
  double f, cx, cy, baseline;
};

struct gc_vision {
  double sigma, huber, outlier, min_depth, max_depth, parallax, condition;
  int iterations;
  int stereo;
};

struct gc_params {
  gc_vision vision;
  double gyro_walk, accel_walk, gravity;
  double floor, limit;
};

// op 0: configure from *cam and regs[0..13] (binary32 words, the last two
// integers); op 1: out[0..15] from the configuration and x. Returns a
// checksum.
uint32_t gs_config(int op, const gc_camera* cam, const uint32_t regs[14], double x, double out[16]);
