// A global struct of arrays (gs_state.cpp: two ping-pong buffers of 32-bit
// words, bytes, 16-bit differences, a nested struct of statistics with a
// 64-bit total) read and written by the top and by two NAVION_NO_INLINE
// sub-modules handed its fields, copied whole into a struct port: the RTL
// against the native kernel, and both against a host model written here,
// over a reset and twelve blocks of random data (state kept across calls).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>

#include "gs_handoff.h"
#include "gs_config_rtl.h"
#include "gs_handoff_rtl.h"
#include "gs_window_rtl.h"
#include "gs_state.h"
#include "gs_state_rtl.h"

namespace {

// The same computation on plain host arrays.
struct Model {
  int32_t ping[kGsN] = {}, pong[kGsN] = {};
  gs_stats s{};
  bool in_pong = false;
  uint32_t step(const int16_t in[kGsN]) {
    in_pong = !in_pong;
    int32_t* cur = in_pong ? pong : ping;
    const int32_t* prev = in_pong ? ping : pong;
    const int32_t k = in_pong ? 3 : -5;
    for (int i = 0; i < kGsN; ++i) cur[i] = in[i] * k + i;
    uint32_t h = 2166136261u;
    uint8_t last = 0;
    for (int i = 0; i < kGsN; ++i) {
      const int32_t d = cur[i] - prev[i];
      h = (h ^ uint32_t(d)) * 16777619u;
      s.hist[uint8_t(d) & 7] = uint16_t(s.hist[uint8_t(d) & 7] + 1);
      s.total += int16_t(d);
      last = uint8_t(d);
    }
    s.last = last;
    ++s.calls;
    return h;
  }
};

void expectSame(const gs_stats& a, const gs_stats& b, const char* what, int block) {
  EXPECT_EQ(a.calls, b.calls) << what << ", block " << block;
  for (int i = 0; i < 8; ++i)
    EXPECT_EQ(a.hist[i], b.hist[i]) << what << " hist " << i << ", block " << block;
  EXPECT_EQ(a.last, b.last) << what << ", block " << block;
  EXPECT_EQ(a.total, b.total) << what << ", block " << block;
}

TEST(CosimGlobalStruct, FieldsHandedToSubmodulesMatchNativeAndTheModel) {
  std::mt19937 rng(29);
  std::uniform_int_distribution<int> d(-30000, 30000);
  gs_stats c{}, r{};
  ASSERT_EQ(gs_state(0, nullptr, &c), 0u);
  ASSERT_EQ(rtl::gs_state(0, nullptr, &r), 0u);
  Model model;
  for (int block = 0; block < 12; ++block) {
    int16_t in[kGsN];
    for (int16_t& x : in) x = int16_t(d(rng));
    std::memset(&c, 0, sizeof c);
    std::memset(&r, 0xa5, sizeof r);
    const uint32_t hm = model.step(in);
    const uint32_t hc = gs_state(1, in, &c);
    const uint32_t hr = rtl::gs_state(1, in, &r);
    EXPECT_EQ(hc, hm) << "C simulation against the model, block " << block;
    expectSame(c, model.s, "C simulation against the model", block);
    EXPECT_EQ(hr, hc) << "RTL against C simulation, block " << block;
    expectSame(r, c, "RTL against C simulation", block);
  }
  std::printf("gs_state: %llu cycles for the last block\n",
              static_cast<unsigned long long>(rtl::gs_state_cycles()));
}

// Whole structs of a global handed to sub-modules (gs_handoff.cpp): the
// RTL against the native kernel, both against a host model, over a reset
// and sixteen steps of random data with large and negative values.
struct HandoffModel {
  gh_acc a{}, b{};
  uint8_t parity = 0;
  static void accumulate(gh_acc& acc, const int32_t in[kGhN], double gain) {
    for (int i = 0; i < kGhN; ++i) {
      acc.sum += in[i];
      acc.scaled += in[i] * gain;
      acc.last[i] = in[i] ^ int32_t(acc.count);
    }
    ++acc.count;
    acc.flags = uint8_t((acc.flags << 1) | (acc.sum < 0 ? 1 : 0));
  }
  uint32_t step(const int32_t in[kGhN], int64_t out[4], double scaled[2], gh_report& r) {
    parity ^= 1;
    accumulate(a, in, 0.5);
    if (parity) accumulate(b, in, 0.75);
    r = gh_report{};
    for (int i = 0; i < kGhN; ++i) {
      const int64_t x = in[i];
      r.negative += x < 0;
      r.large += x > 1000;
      r.small += x <= 1000 && x > -1000;
      r.largest = x * x > r.largest ? x * x : r.largest;
      ++r.used;
    }
    r.issues = r.large > kGhN / 2 ? 1u : 0u;
    out[0] = a.sum, out[1] = a.count, out[2] = b.sum, out[3] = b.count;
    scaled[0] = a.scaled, scaled[1] = b.scaled;
    uint32_t h = 2166136261u;
    for (int i = 0; i < kGhN; ++i)
      h = (h ^ uint32_t(a.last[i]) ^ (uint32_t(b.last[i]) << 1)) * 16777619u;
    return h ^ a.flags ^ (uint32_t(b.flags) << 8);
  }
};

void expectSameReport(const gh_report& x, const gh_report& y, const char* what, int step) {
  EXPECT_EQ(x.issues, y.issues) << what << ", step " << step;
  EXPECT_EQ(x.used, y.used) << what << ", step " << step;
  EXPECT_EQ(x.small, y.small) << what << ", step " << step;
  EXPECT_EQ(x.large, y.large) << what << ", step " << step;
  EXPECT_EQ(x.negative, y.negative) << what << ", step " << step;
  EXPECT_EQ(x.largest, y.largest) << what << ", step " << step;
}

TEST(CosimGlobalStruct, WholeStructsHandedToSubmodulesMatchNativeAndTheModel) {
  std::mt19937 rng(31);
  std::uniform_int_distribution<int32_t> d(-3000000, 3000000);
  int64_t oc[4], orr[4], om[4];
  double sc[2], sr[2], sm[2];
  gh_report rc{}, rr{}, rm{};
  ASSERT_EQ(gs_handoff(0, nullptr, oc, sc, &rc), 0u);
  ASSERT_EQ(rtl::gs_handoff(0, nullptr, orr, sr, &rr), 0u);
  HandoffModel model;
  for (int step = 0; step < 16; ++step) {
    int32_t in[kGhN];
    for (int32_t& x : in) x = step % 3 == 0 ? d(rng) % 2000 : d(rng);
    std::memset(&rr, 0xa5, sizeof rr);
    const uint32_t hm = model.step(in, om, sm, rm);
    const uint32_t hc = gs_handoff(1, in, oc, sc, &rc);
    const uint32_t hr = rtl::gs_handoff(1, in, orr, sr, &rr);
    EXPECT_EQ(hc, hm) << "C simulation against the model, step " << step;
    expectSameReport(rc, rm, "C simulation against the model", step);
    EXPECT_EQ(hr, hc) << "RTL against C simulation, step " << step;
    expectSameReport(rr, rc, "RTL against C simulation", step);
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(sc[k], sm[k]) << "C simulation against the model, scaled_out[" << k << "], step "
                              << step;
      EXPECT_EQ(std::memcmp(&sr[k], &sc[k], sizeof(double)), 0)
          << "RTL against C simulation, scaled_out[" << k << "], step " << step << ": " << sr[k]
          << " vs " << sc[k];
    }
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(oc[k], om[k]) << "C simulation against the model, acc_out[" << k << "], step "
                              << step;
      EXPECT_EQ(orr[k], oc[k]) << "RTL against C simulation, acc_out[" << k << "], step " << step;
    }
  }
}

// The chip's IMU window in small (gs_window.h): an accumulator copied whole
// into a window slot at a variable index by a sub-module, read back by
// another; every output bit-identical to the native build.
TEST(CosimGlobalStruct, AccumulatorCopiedIntoAWindowSlotMatchesNative) {
  std::mt19937 rng(97);
  std::uniform_real_distribution<double> d(-2.0, 2.0);
  ASSERT_EQ(gs_window(0, nullptr, nullptr), 0u);
  ASSERT_EQ(rtl::gs_window(0, nullptr, nullptr), 0u);
  const int ops[] = {1, 1, 2, 3, 1, 2, 1, 1, 1, 2, 3, 2, 2, 3, 0, 1, 2, 3};
  int step = 0;
  for (int op : ops) {
    double in[4], oc[8] = {}, orr[8] = {};
    for (double& x : in) x = d(rng);
    const uint32_t hc = gs_window(op, in, oc);
    const uint32_t hr = rtl::gs_window(op, in, orr);
    EXPECT_EQ(hr, hc) << "op " << op << ", step " << step;
    for (int k = 0; k < 8; ++k)
      EXPECT_EQ(std::memcmp(&orr[k], &oc[k], sizeof(double)), 0)
          << "out[" << k << "], op " << op << ", step " << step << ": RTL " << orr[k] << ", native "
          << oc[k];
    ++step;
  }
}

// The chip's back-end configuration in small (gs_config.h): a camera copied
// from a pointer, parameters with a nested struct of doubles and ints from
// register words, read field by field by a sub-module.
TEST(CosimGlobalStruct, ConfigurationHandedToASubmoduleMatchesNative) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(0.5, 3.0);
  for (int trial = 0; trial < 3; ++trial) {
    gc_camera cam;
    for (double& v : cam.R) v = d(rng);
    for (double& v : cam.t) v = d(rng);
    cam.f = 400.0 + d(rng);
    cam.cx = 370.0 + d(rng);
    cam.cy = 240.0 + d(rng);
    cam.baseline = 0.11 * d(rng);
    uint32_t regs[14];
    for (int k = 0; k < 12; ++k) {
      const float f = float(d(rng));
      std::memcpy(&regs[k], &f, sizeof f);
    }
    regs[12] = 7u + uint32_t(trial);
    regs[13] = uint32_t(trial);
    ASSERT_EQ(gs_config(0, &cam, regs, 0.0, nullptr), 0u);
    ASSERT_EQ(rtl::gs_config(0, &cam, regs, 0.0, nullptr), 0u);
    for (int step = 0; step < 3; ++step) {
      const double x = d(rng);
      double oc[16] = {}, orr[16] = {};
      const uint32_t hc = gs_config(1, nullptr, nullptr, x, oc);
      const uint32_t hr = rtl::gs_config(1, nullptr, nullptr, x, orr);
      EXPECT_EQ(hr, hc) << "trial " << trial << ", step " << step;
      for (int k = 0; k < 16; ++k)
        EXPECT_EQ(std::memcmp(&orr[k], &oc[k], sizeof(double)), 0)
            << "out[" << k << "], trial " << trial << ": RTL " << orr[k] << ", native " << oc[k];
    }
  }
}

}  // namespace
