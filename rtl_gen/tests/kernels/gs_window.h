// A window of accumulated intervals, as the chip's back end keeps its IMU
// factors (cosim/cosim_global_struct_test.cpp): a global holds an
// accumulator of mixed fields (doubles, an int among them, arrays) and a
// window with an array of such accumulators. Sub-modules update the
// accumulator in place, copy it whole into the window's next slot (a
// variable index), and read the window back.
#pragma once

#include <cstdint>

constexpr int kGwSlots = 4;

// A template, as the chip's ife::preint<double>: its IR name has no
// template arguments. Large enough (37 words) that its copy stays a loop.
template <class T>
struct gw_interval_t {
  T bias[3];
  T delta[4];
  int steps;  // 4 bytes of padding after it
  T cov[9];
  T wide[20];
};
using gw_interval = gw_interval_t<double>;

struct gw_window {
  int n;
  int oldest;
  double x[kGwSlots];
  gw_interval imu[kGwSlots];
};

// op 0 resets; op 1 accumulates in[0..3] into a fresh step interval and
// into the interval (one sub-module, two call sites); op 2 appends
// the interval to the window (returns 0 when full) and starts a new one;
// op 3 writes the window's summary to out[0..7]. Returns a checksum.
uint32_t gs_window(int op, const double in[4], double out[8]);
