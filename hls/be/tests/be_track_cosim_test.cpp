// The track memory's RTL (rtl_gen's Verilog of navion_be_track_top,
// Verilated) against the same top compiled natively, on the same random
// traffic (inserts in and out of range, on occupied entries and into a full
// store; lookups; age-outs): every output of every call and, at the end,
// every word of the five memories bit-exact. Cycles per operation printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <random>

#include "be_track_rtl.h"
#include "navion/be/be_tops.h"

using namespace navion::tops;

namespace {

struct Ports {
  be_track_store s;
};

void call(bool use_rtl, int op, int k, int f, int a, int okf, const std::uint64_t z[3], int right,
          be_track_store& s, int* ok_out, std::uint64_t* z_out, int* r_out, int* res) {
  if (use_rtl) {
    rtl::navion_be_track_top(op, k, f, a, okf, z, right, s.sparse, &s.z[0][0], s.obs_kf, s.right,
                             s.free_list, &s.free_count, ok_out, z_out, r_out, res);
  } else {
    navion_be_track_top(op, k, f, a, okf, z, right, s.sparse, &s.z[0][0], s.obs_kf, s.right,
                        s.free_list, &s.free_count, ok_out, z_out, r_out, res);
  }
}

TEST(CosimBeTrackStore, RandomTrafficBitExact) {
  auto c = std::make_unique<Ports>(), r = std::make_unique<Ports>();
  const std::uint64_t zero[3] = {0, 0, 0};
  int okc = 0, okr = 0, rc = 0, rr = 0, resc[2] = {0, 0}, resr[2] = {0, 0};
  std::uint64_t zc[3] = {0, 0, 0}, zr[3] = {0, 0, 0};
  call(false, kTrackInit, 0, 0, 0, 0, zero, 0, c->s, &okc, zc, &rc, resc);
  call(true, kTrackInit, 0, 0, 0, 0, zero, 0, r->s, &okr, zr, &rr, resr);
  const std::uint64_t init_cycles = rtl::navion_be_track_top_cycles();
  ASSERT_EQ(resr[1], 4000);
  std::mt19937 rng(23);
  std::uniform_int_distribution<int> op(0, 99), kd(-1, 20), fd(0, 20), ad(-1, 10), kfd(0, 19);
  std::uniform_int_distribution<std::uint64_t> zd;
  std::uint64_t cyc[4] = {init_cycles, 0, 0, 0}, calls[4] = {1, 0, 0, 0},
                worst[4] = {init_cycles, 0, 0, 0};
  for (int n = 0; n < 6000; ++n) {
    const int o = op(rng);
    const int kind = o < 70 ? kTrackInsert : (o < 98 ? kTrackLookup : kTrackAgeOut);
    const int k = kd(rng), f = fd(rng), a = ad(rng), okf = kfd(rng),
              right = static_cast<int>(rng() & 1);
    const std::uint64_t z[3] = {zd(rng), zd(rng), zd(rng)};
    okc = okr = rc = rr = -7;
    zc[0] = zc[1] = zc[2] = zr[0] = zr[1] = zr[2] = 0;
    call(false, kind, k, f, a, okf, z, right, c->s, &okc, zc, &rc, resc);
    call(true, kind, k, f, a, okf, z, right, r->s, &okr, zr, &rr, resr);
    const std::uint64_t cy = rtl::navion_be_track_top_cycles();
    cyc[kind] += cy;
    ++calls[kind];
    worst[kind] = std::max(worst[kind], cy);
    ASSERT_EQ(resr[0], resc[0]) << "call " << n << " op " << kind;
    ASSERT_EQ(resr[1], resc[1]) << "call " << n;
    if (kind == kTrackLookup && resc[0] == 0) {
      ASSERT_EQ(okr, okc) << "call " << n;
      ASSERT_EQ(rr, rc) << "call " << n;
      for (int q = 0; q < 3; ++q) ASSERT_EQ(zr[q], zc[q]) << "call " << n;
    }
  }
  int diff = 0;
  for (int e = 0; e < be_track_store::kEntries; ++e)
    diff += c->s.sparse[e].to_int64() != r->s.sparse[e].to_int64();
  for (int d = 0; d < 4000; ++d) {
    for (int q = 0; q < 3; ++q) diff += c->s.z[d][q] != r->s.z[d][q];
    diff += c->s.obs_kf[d].to_int64() != r->s.obs_kf[d].to_int64();
    diff += c->s.right[d].to_int64() != r->s.right[d].to_int64();
    diff += c->s.free_list[d].to_int64() != r->s.free_list[d].to_int64();
  }
  EXPECT_EQ(diff, 0) << "memory words differ after the traffic";
  EXPECT_EQ(c->s.free_count, r->s.free_count);
  const char* names[4] = {"init", "insert", "lookup", "age-out"};
  for (int q = 0; q < 4; ++q)
    std::printf("%-8s %6llu calls, %8.1f cycles on average, %llu at most\n", names[q],
                static_cast<unsigned long long>(calls[q]),
                calls[q] ? static_cast<double>(cyc[q]) / static_cast<double>(calls[q]) : 0.0,
                static_cast<unsigned long long>(worst[q]));
  std::printf("live observations at the end: %d\n", 4000 - c->s.free_count);
}

}  // namespace
