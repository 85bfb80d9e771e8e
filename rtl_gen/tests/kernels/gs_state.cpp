#include "gs_state.h"

#include "navion/hls_pragmas.h"

namespace {

struct gs_memory {
  int32_t ping[kGsN], pong[kGsN];  // the previous block and this one, alternating
  uint8_t bytes[kGsN];
  int16_t delta[kGsN];
  gs_stats stats;
  bool in_pong;  // this block goes to pong
};

gs_memory g_mem;

}  // namespace

// The block scaled into dst (a field of the caller's global, written by the callee).
NAVION_NO_INLINE static void gs_scale(const int16_t in[kGsN], int32_t dst[kGsN], int32_t k) {
  for (int i = 0; i < kGsN; ++i) dst[i] = in[i] * k + i;
}

// Differences of this block against the previous one, and their low bytes.
NAVION_NO_INLINE static uint32_t gs_diff(const int32_t cur[kGsN], const int32_t prev[kGsN],
                                         int16_t delta[kGsN], uint8_t bytes[kGsN]) {
  uint32_t h = 2166136261u;
  for (int i = 0; i < kGsN; ++i) {
    const int32_t d = cur[i] - prev[i];
    delta[i] = static_cast<int16_t>(d);
    bytes[i] = static_cast<uint8_t>(d);
    h = (h ^ uint32_t(d)) * 16777619u;
  }
  return h;
}

uint32_t gs_state(int op, const int16_t in[kGsN], gs_stats* out) {
  gs_memory& m = g_mem;
  if (op == 0) {
    for (int i = 0; i < kGsN; ++i) m.ping[i] = m.pong[i] = 0;
    for (int i = 0; i < 8; ++i) m.stats.hist[i] = 0;
    m.stats.calls = 0;
    m.stats.total = 0;
    m.stats.last = 0;
    m.in_pong = false;
    return 0;
  }
  m.in_pong = !m.in_pong;
  uint32_t h;
  if (m.in_pong) {
    gs_scale(in, m.pong, 3);
    h = gs_diff(m.pong, m.ping, m.delta, m.bytes);
  } else {
    gs_scale(in, m.ping, -5);
    h = gs_diff(m.ping, m.pong, m.delta, m.bytes);
  }
  for (int i = 0; i < kGsN; ++i) {
    m.stats.hist[m.bytes[i] & 7] = static_cast<uint16_t>(m.stats.hist[m.bytes[i] & 7] + 1);
    m.stats.total += m.delta[i];
  }
  m.stats.last = m.bytes[kGsN - 1];
  ++m.stats.calls;
  *out = m.stats;
  return h;
}
