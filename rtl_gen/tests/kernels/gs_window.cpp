#include "gs_window.h"

#include <cstring>

#include "navion/hls_pragmas.h"

namespace {

struct gw_memory {
  gw_interval step;  // the last op 1's interval alone
  gw_interval acc;   // since the last append
  gw_window w;
};

gw_memory g_gw;

}  // namespace

NAVION_NO_INLINE static void gw_accumulate(gw_interval& s, const double in[4]) {
  for (int k = 0; k < 4; ++k) s.delta[k] += in[k] * 0.5;
  for (int k = 0; k < 9; ++k) s.cov[k] = s.cov[k] * 0.75 + in[k % 4] * in[(k + 1) % 4];
  s.bias[s.steps % 3] += in[0] - in[3];
  for (int k = 0; k < 20; ++k) s.wide[k] += in[k % 4] * double(k);
  ++s.steps;
}

NAVION_NO_INLINE static int gw_append(gw_window& w, const gw_interval& pim) {
  if (w.n >= kGwSlots) return 0;
  const int n = w.n;
  w.x[n] = pim.delta[0] + pim.cov[4];
  w.imu[n] = pim;
  w.n = n + 1;
  if (n + 1 == kGwSlots) w.oldest = pim.steps;
  return 1;
}

NAVION_NO_INLINE static double gw_summarize(const gw_window& w, double out[8]) {
  double s = 0.0;
  for (int i = 0; i < w.n; ++i) {
    const gw_interval& v = w.imu[i];
    s += v.cov[8] * 2.0 + v.delta[3] + double(v.steps) + v.bias[2] + w.x[i] + v.wide[19];
    out[i] = v.cov[i] - v.bias[i % 3];
  }
  out[4] = s;
  out[5] = double(w.n);
  out[6] = double(w.oldest);
  return s;
}

static void gw_reset(gw_interval& s) {
  for (int k = 0; k < 3; ++k) s.bias[k] = 0.0;
  for (int k = 0; k < 4; ++k) s.delta[k] = 0.0;
  for (int k = 0; k < 9; ++k) s.cov[k] = 0.0;
  for (int k = 0; k < 20; ++k) s.wide[k] = 0.0;
  s.steps = 0;
}

uint32_t gs_window(int op, const double in[4], double out[8]) {
  gw_memory& m = g_gw;
  if (op == 0) {
    gw_reset(m.step);
    gw_reset(m.acc);
    m.w.n = 0;
    m.w.oldest = 0;
    return 0;
  }
  if (op == 1) {
    // One sub-module, two call sites on two accumulators of the global.
    gw_reset(m.step);
    gw_accumulate(m.step, in);
    gw_accumulate(m.acc, in);
    uint64_t b = 0;
    std::memcpy(&b, &m.step.cov[4], sizeof b);
    return uint32_t(m.acc.steps) ^ uint32_t(b >> 7);
  }
  if (op == 2) {
    const int ok = gw_append(m.w, m.acc);
    gw_reset(m.acc);
    return uint32_t(ok) | uint32_t(m.w.n) << 4;
  }
  const double s = gw_summarize(m.w, out);
  uint64_t b = 0;
  std::memcpy(&b, &s, sizeof b);
  return uint32_t(b ^ (b >> 32));
}
