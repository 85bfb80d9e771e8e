// GV in RTL against C simulation, bit-exact (inlier flags, translation,
// status, inlier count, iterations): stereo 1-point and mono 2-point RANSAC
// on random scenes with 30 % outliers and on random bearings / points.
// Cycles per call reported.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "navion/gv/gv_tops.h"
#include "gv_mono_rtl.h"
#include "gv_stereo_rtl.h"

namespace {

using namespace navion::tops;
constexpr int kN = kGvMaxMatches;

struct Data {
  std::vector<double> a, b;  // 3 per match
  double R[9];
};

// Points in front of the camera, a small rotation, a translation, outliers.
Data scene(int n, std::uint32_t seed, bool bearings) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Data d;
  const double ang = 0.05 * u(rng), c = std::cos(ang), s = std::sin(ang);
  const double R[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
  for (int k = 0; k < 9; ++k) d.R[k] = R[k];
  const double t[3] = {0.3 * u(rng), 0.1 * u(rng), 0.2};
  for (int i = 0; i < n; ++i) {
    double p[3] = {4 * u(rng), 3 * u(rng), 5 + 4 * u(rng)}, q[3];
    for (int k = 0; k < 3; ++k)
      q[k] = R[3 * k] * p[0] + R[3 * k + 1] * p[1] + R[3 * k + 2] * p[2] + t[k];
    if (u(rng) < -0.4)
      for (int k = 0; k < 3; ++k) q[k] = (k == 2 ? 5 : 3) + 3 * u(rng);
    const double np = bearings ? std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) : 1;
    const double nq = bearings ? std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]) : 1;
    for (int k = 0; k < 3; ++k) {
      d.a.push_back(p[k] / np + (bearings ? 1e-4 : 0.03) * u(rng));
      d.b.push_back(q[k] / nq + (bearings ? 1e-4 : 0.03) * u(rng));
    }
  }
  return d;
}

std::vector<std::uint8_t> budget(int n, int sample) {
  // ransac_iterations at probability 0.995, cap 100.
  std::vector<std::uint8_t> t(kN + 1);
  for (int c = 0; c <= kN; ++c) {
    const double good = std::pow(static_cast<double>(c) / n, sample);
    const double it = good >= 1   ? 1
                      : good <= 0 ? 100
                                  : std::ceil(std::log(0.005) / std::log(1 - good));
    t[c] = static_cast<std::uint8_t>(std::min(100.0, it));
  }
  return t;
}

template <class T, class F, class G>
void run(const Data& d, int n, int sample, const char* what, F native, G rtl_call,
         std::uint64_t (*cycles)()) {
  std::vector<T> a(3 * kN), b(3 * kN);
  for (int i = 0; i < 3 * n; ++i) {
    a[i] = T(d.a[i]);
    b[i] = T(d.b[i]);
  }
  std::vector<gv_rot> R(9);
  for (int k = 0; k < 9; ++k) R[k] = gv_rot(d.R[k]);
  const auto table = budget(n, sample);
  std::vector<std::uint8_t> ia(kN, 7), ib(kN, 7);
  std::int32_t ta[3], tb[3], ra[3], rb[3];
  native(a.data(), b.data(), R.data(), table.data(), ia.data(), ta, ra);
  rtl_call(a.data(), b.data(), R.data(), table.data(), ib.data(), tb, rb);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(ta[k], tb[k]) << what << ": t[" << k << "]";
    EXPECT_EQ(ra[k], rb[k]) << what << ": result[" << k << "] (status, inliers, iterations)";
  }
  int diff = 0;
  for (int i = 0; i < kN; ++i) diff += ia[i] != ib[i];
  EXPECT_EQ(diff, 0) << what << ": inlier flags";
  std::printf("[ measured ] %s: %d matches, status %d, %d inliers, %d iterations, %llu cycles\n",
              what, n, ra[0], ra[1], ra[2], static_cast<unsigned long long>(cycles()));
}

}  // namespace

TEST(CosimGv, StereoBitExact) {
  for (const int n : {200, 37}) {
    const Data d = scene(n, static_cast<std::uint32_t>(n), false);
    run<gv_point>(
        d, n, 1, n == 200 ? "stereo, 200 matches" : "stereo, 37 matches",
        [&](auto* a, auto* b, auto* R, auto* tab, auto* in, auto* t, auto* r) {
          navion_gv_stereo_top(a, b, R, n, 100, 5, 65536, 12345, tab, in, t, r);
        },
        [&](auto* a, auto* b, auto* R, auto* tab, auto* in, auto* t, auto* r) {
          rtl::navion_gv_stereo_top(a, b, R, n, 100, 5, 65536, 12345, tab, in, t, r);
        },
        &rtl::navion_gv_stereo_top_cycles);
  }
}

TEST(CosimGv, MonoBitExact) {
  for (const int n : {200, 41}) {
    const Data d = scene(n, static_cast<std::uint32_t>(n + 1), true);
    run<gv_bearing>(
        d, n, 2, n == 200 ? "mono, 200 matches" : "mono, 41 matches",
        [&](auto* a, auto* b, auto* R, auto* tab, auto* in, auto* t, auto* r) {
          navion_gv_mono_top(a, b, R, n, 100, 10, 8418, 12345, tab, in, t, r);
        },
        [&](auto* a, auto* b, auto* R, auto* tab, auto* in, auto* t, auto* r) {
          rtl::navion_gv_mono_top(a, b, R, n, 100, 10, 8418, 12345, tab, in, t, r);
        },
        &rtl::navion_gv_mono_top_cycles);
  }
}
