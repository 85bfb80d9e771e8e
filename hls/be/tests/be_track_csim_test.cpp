// The BE track memory top against a std::map reference on random traffic:
// inserts at random (keyframe, feature, age) entries (some outside the
// table, some on occupied entries), lookups of random entries, and age-outs
// of keyframe rows; at times the store is driven to its 4,000 observations
// so that inserts must report it full. Every operation's status, every
// looked-up value and the free count must equal the reference's (exact).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <tuple>

#include "navion/be/be_tops.h"

using namespace navion::tops;
namespace bk = navion::kernels::be;

namespace {

struct RefObs {
  int kf;
  std::array<std::uint64_t, 3> z;
  bool right;
};

TEST(BeTrackStore, MatchesMapOnRandomTraffic) {
  auto store = std::make_unique<be_track_store>();
  std::map<std::tuple<int, int, int>, RefObs> ref;
  int out_kf = 0, out_right = 0, res[2] = {0, 0};
  std::uint64_t zo[3] = {0, 0, 0};
  const std::uint64_t zero[3] = {0, 0, 0};
  be_track_call(kTrackInit, 0, 0, 0, 0, zero, 0, store.get(), &out_kf, zo, &out_right, res);
  ASSERT_EQ(res[1], 4000);
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> op(0, 99), kd(-1, 20), fd(-1, 200), ad(-1, 10), kfd(0, 19);
  std::uniform_int_distribution<std::uint64_t> zd;  // any binary64 bits, NaNs included
  long counts[5] = {0, 0, 0, 0, 0};
  int fills = 0;
  for (int n = 0; n < 200000; ++n) {
    const int o = op(rng);
    // One phase in five is inserts and lookups only: the store fills up.
    const bool filling = (n / 8000) % 5 == 4;
    if (o < (filling ? 90 : 55)) {
      const int k = kd(rng), f = fd(rng), a = ad(rng), okf = kfd(rng);
      const std::uint64_t z[3] = {zd(rng), zd(rng), zd(rng)};
      const int right = static_cast<int>(rng() & 1);
      be_track_call(kTrackInsert, k, f, a, okf, z, right, store.get(), &out_kf, zo, &out_right,
                    res);
      int expect = bk::kTrackOk;
      const auto key = std::make_tuple(k, f, a);
      if (k < 0 || k >= 20 || f < 0 || f >= 200 || a < 0 || a >= 10) {
        expect = bk::kTrackOutOfRange;
      } else if (ref.count(key)) {
        expect = bk::kTrackOccupied;
      } else if (ref.size() == 4000) {
        expect = bk::kTrackFull;
      } else {
        ref[key] = {okf, {z[0], z[1], z[2]}, right != 0};
      }
      ASSERT_EQ(res[0], expect) << "insert " << n << " at (" << k << ", " << f << ", " << a << ")";
      ++counts[expect];
      if (expect == bk::kTrackFull) ++fills;
    } else if (o < 99 || filling) {
      // Half of the lookups hit a live entry.
      int k = kd(rng), f = fd(rng), a = ad(rng);
      if (!ref.empty() && (rng() & 1)) {
        auto it = ref.begin();
        std::advance(it, static_cast<long>(rng() % std::min<std::size_t>(ref.size(), 64)));
        std::tie(k, f, a) = it->first;
      }
      be_track_call(kTrackLookup, k, f, a, 0, zero, 0, store.get(), &out_kf, zo, &out_right, res);
      const auto it = ref.find(std::make_tuple(k, f, a));
      if (k < 0 || k >= 20 || f < 0 || f >= 200 || a < 0 || a >= 10) {
        ASSERT_EQ(res[0], bk::kTrackOutOfRange);
      } else if (it == ref.end()) {
        ASSERT_EQ(res[0], bk::kTrackMissing) << "lookup " << n;
      } else {
        ASSERT_EQ(res[0], bk::kTrackOk) << "lookup " << n;
        ASSERT_EQ(out_kf, it->second.kf);
        ASSERT_EQ(out_right != 0, it->second.right);
        for (int c = 0; c < 3; ++c) ASSERT_EQ(zo[c], it->second.z[static_cast<std::size_t>(c)]);
      }
    } else {
      const int k = kd(rng);
      be_track_call(kTrackAgeOut, k, 0, 0, 0, zero, 0, store.get(), &out_kf, zo, &out_right, res);
      int expect = 0;
      for (auto it = ref.begin(); it != ref.end();) {
        if (std::get<0>(it->first) == k) {
          it = ref.erase(it);
          ++expect;
        } else {
          ++it;
        }
      }
      ASSERT_EQ(res[0], expect) << "age-out " << n << " of row " << k;
    }
    ASSERT_EQ(res[1], 4000 - static_cast<int>(ref.size())) << "free count after operation " << n;
  }
  std::printf("inserts: %ld ok, %ld out of range, %ld occupied, %ld full; %zu live at the end\n",
              counts[0], counts[1], counts[2], counts[3], ref.size());
  EXPECT_GT(fills, 0) << "the traffic never filled the store";
}

TEST(BeTrackStore, MemoryBits) {
  // 40,000 x 12-bit pointers; 4,000 x (3 doubles + 5-bit keyframe + flag).
  EXPECT_EQ(be_track_store::bits_sparse(), 480000);
  EXPECT_EQ(be_track_store::bits_dense(), 4000 * 198);
  EXPECT_EQ(be_track_store::kNull, 4095);
}

}  // namespace
