// The body of the clock-gate kernels (cg_plain.cpp without rtl_gen
// --clock-gate, cg_gated.cpp with it): sub-modules that are busy in turn, a
// pipelined loop with a multiplier, binary64 units, a table kept across calls
// in the caller's memory, a nested sub-module, and a function called from two
// sites. Both tops run this code, so their RTL must agree bit for bit and
// cycle for cycle.
#pragma once

#include <cstdint>

#include "navion/hls_pragmas.h"

constexpr int kCgN = 48;

namespace cg {

// The histogram of all calls so far: a global of the top, handed to the
// sub-module as a parameter (its port on the top's memory).
static uint16_t g_hist[16];

// A pipelined multiply-accumulate over the block.
NAVION_NO_INLINE static int32_t filter(const int32_t in[kCgN], int32_t out[kCgN], int32_t k) {
  uint32_t acc = 0;  // wraps, as the hardware does (no signed overflow in C++)
  NAVION_PIPELINE(1)
  for (int i = 0; i < kCgN; ++i) {
    acc += uint32_t(in[i]) * uint32_t(k);
    out[i] = int32_t(acc ^ uint32_t(in[i] >> 3));
  }
  return int32_t(acc);
}

NAVION_NO_INLINE static uint32_t bucket(int32_t x) {
  const uint32_t u = uint32_t(x);
  return (u ^ (u >> 4) ^ (u >> 9)) & 15u;
}

// The table updated across calls, and a nested sub-module per element.
NAVION_NO_INLINE static uint32_t histogram(const int32_t in[kCgN], uint16_t hist[16]) {
  uint32_t most = 0;
  for (int i = 0; i < kCgN; ++i) {
    const uint32_t b = bucket(in[i]);
    const uint16_t n = uint16_t(hist[b] + 1u);
    hist[b] = n;
    if (n > most) most = n;
  }
  return most;
}

// Binary64 arithmetic: a scaled sum of squares and its root.
NAVION_NO_INLINE static double energy(const int32_t in[kCgN], double gain) {
  double s = 0.0;
  for (int i = 0; i < kCgN; ++i) s += double(in[i]) * double(in[i]) * gain;
  return s / double(kCgN) + gain;
}

static inline uint32_t run(int op, const int32_t in[kCgN], int32_t out[kCgN], double* e) {
  if (op == 0) {
    for (int b = 0; b < 16; ++b) g_hist[b] = 0;
    return 0;
  }
  const int32_t a = filter(in, out, op);
  uint32_t idle = 0;  // a stretch in which every sub-module is idle
  for (int i = 0; i < op * 3; ++i) idle = idle * 33u + uint32_t(out[i % kCgN]);
  const uint32_t h = histogram(out, g_hist);
  *e = energy(in, double(op) * 0.25);
  int32_t again[kCgN];
  for (int i = 0; i < kCgN; ++i) again[i] = out[i];
  const int32_t b = filter(again, out, a & 7);
  return uint32_t(a) ^ (uint32_t(b) << 1) ^ (h << 20) ^ idle;
}

}  // namespace cg
