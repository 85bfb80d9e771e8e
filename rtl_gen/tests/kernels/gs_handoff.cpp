#include "gs_handoff.h"

#include "navion/hls_pragmas.h"

namespace {

struct gh_memory {
  uint8_t parity;
  gh_acc a;
  gh_acc b;
  gh_report rep;
};

gh_memory g_gh;

gh_report summarize(const int32_t in[kGhN]) {
  gh_report r{};
  for (int i = 0; i < kGhN; ++i) {
    const int32_t x = in[i];
    if (x < 0) ++r.negative;
    if (x > 1000) {
      ++r.large;
    } else if (x > -1000) {
      ++r.small;
    }
    if (int64_t(x) * x > r.largest) r.largest = int64_t(x) * x;
    ++r.used;
  }
  r.issues = r.large > kGhN / 2 ? 1u : 0u;
  return r;
}

}  // namespace

// The accumulator updated in place (read and written by the callee).
NAVION_NO_INLINE static void gh_accumulate(gh_acc& acc, const int32_t in[kGhN], double gain) {
  for (int i = 0; i < kGhN; ++i) {
    acc.sum += in[i];
    acc.scaled += in[i] * gain;
    acc.last[i] = in[i] ^ int32_t(acc.count);
  }
  ++acc.count;
  acc.flags = static_cast<uint8_t>((acc.flags << 1) | (acc.sum < 0 ? 1 : 0));
}

// The report as a whole, assigned from a function returning it.
NAVION_NO_INLINE static void gh_summarize(const int32_t in[kGhN], gh_report& rep) {
  rep = summarize(in);
}

uint32_t gs_handoff(int op, const int32_t in[kGhN], int64_t acc_out[4], double scaled_out[2],
                    gh_report* rep_out) {
  gh_memory& m = g_gh;
  if (op == 0) {
    m.parity = 0;
    m.a = gh_acc{};
    m.b = gh_acc{};
    m.rep = gh_report{};
    return 0;
  }
  m.parity = static_cast<uint8_t>(m.parity ^ 1);
  gh_accumulate(m.a, in, 0.5);
  if (m.parity) gh_accumulate(m.b, in, 0.25 * (m.parity + 2));
  gh_summarize(in, m.rep);
  acc_out[0] = m.a.sum;
  acc_out[1] = m.a.count;
  acc_out[2] = m.b.sum;
  acc_out[3] = m.b.count;
  scaled_out[0] = m.a.scaled;
  scaled_out[1] = m.b.scaled;
  *rep_out = m.rep;
  uint32_t h = 2166136261u;
  for (int i = 0; i < kGhN; ++i)
    h = (h ^ uint32_t(m.a.last[i]) ^ (uint32_t(m.b.last[i]) << 1)) * 16777619u;
  return h ^ m.a.flags ^ (uint32_t(m.b.flags) << 8);
}
