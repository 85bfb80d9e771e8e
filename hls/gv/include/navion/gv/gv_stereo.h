// GV, stereo: 1-point RANSAC for the translation with the rotation known
// from the gyroscope (paper section 2.1, Civera et al. 2009), in fixed
// point, as golden's stereo_ransac (golden/vfe/src/ransac.cpp): every match
// proposes t_i = p_curr - R p_prev; a sample drawn by the shared generator
// (lfsr.h, golden's sequence) is scored by the matches whose t_i lies within
// the threshold of it; the iteration budget shrinks with the best inlier
// ratio; the best set is then refined by the mean of its t_i, re-scored, up
// to three rounds while it does not shrink.
//
// The iteration budget for a given inlier count (golden's
// ransac_iterations: logs and powers) comes in as a table indexed by the
// count, filled per call by the host for the call's number of matches.
//
// Formats: points in metres at 16 fraction bits with 8 integer bits
// (+-128 m; SM keeps points within 15 m), rotations at 16 fraction bits.
#pragma once

#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/common/lfsr.h"
#include "navion/types/fixed.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

namespace gvk {

enum status : std::uint8_t {  // same order as golden::vfe::RansacStatus
  kOk = 0,
  kTooFewPoints = 1,
  kTooFewInliers = 2,
  kLowParallax = 3,
};

inline constexpr int kFrac = 16;
using rot = fixed<18, 2, true>;    // rotation entries, |r| <= 1
using point = fixed<24, 8, true>;  // metres
using raw_rot = integer<18, true>;
using raw_point = integer<24, true>;
// t_i = p_curr - R p_prev: |R p| <= sqrt(3) * 128 m; 16 fraction bits and
// 10 integer bits hold it, 27 bits with the sign.
using raw_t = integer<27, true>;
using raw_d = integer<28, true>;   // t_i - t
using dist2 = integer<60, false>;  // |t_i - t|^2 at 32 fraction bits, < 3 * 2^54

struct result {
  int status;
  int inliers;
  int iterations;
};

NAVION_INLINE raw_t rotate_row(const raw_rot r0, const raw_rot r1, const raw_rot r2,
                               const raw_point x, const raw_point y, const raw_point z) {
  // Products at 32 fraction bits, |.| < 2^41 each; rounded back to 16.
  using acc = integer<44, true>;
  const acc s = acc(acc(r0 * x) + acc(r1 * y) + acc(r2 * z) + acc(1 << (kFrac - 1)));
  return raw_t(s >> kFrac);
}

}  // namespace gvk

template <int MAXN, int MAX_IT>
gvk::result ransac_stereo1(const gvk::point p_prev[3 * MAXN], const gvk::point p_curr[3 * MAXN],
                           const gvk::rot R[9], int n, int max_iterations, int min_inliers,
                           int threshold_raw, std::uint32_t seed,
                           const std::uint8_t needed_for[MAXN + 1], std::uint8_t inliers[MAXN],
                           std::int32_t t_out[3]) {
  static_assert(MAXN <= 255, "sample indices and counts stay below 256 (lfsr32::below)");
  using namespace gvk;
  raw_t tx[MAXN];
  raw_t ty[MAXN];
  raw_t tz[MAXN];
  std::uint8_t refined[MAXN];
  result res{kTooFewPoints, 0, 0};
  t_out[0] = t_out[1] = t_out[2] = 0;
s1_clear:
  for (int i = 0; i < MAXN; ++i) inliers[i] = 0;
  if (n > MAXN) n = MAXN;  // the arrays hold MAXN matches
  if (n < min_inliers || n <= 0) return res;
  raw_rot r[9];
s1_rotation:
  for (int k = 0; k < 9; ++k) r[k] = raw_rot(R[k].template slc<18>(0));
s1_hypotheses:
  for (int i = 0; i < MAXN; ++i) {
    if (i >= n) break;
    const raw_point x = raw_point(p_prev[3 * i].template slc<24>(0));
    const raw_point y = raw_point(p_prev[3 * i + 1].template slc<24>(0));
    const raw_point z = raw_point(p_prev[3 * i + 2].template slc<24>(0));
    tx[i] =
        raw_t(raw_point(p_curr[3 * i].template slc<24>(0)) - rotate_row(r[0], r[1], r[2], x, y, z));
    ty[i] = raw_t(raw_point(p_curr[3 * i + 1].template slc<24>(0)) -
                  rotate_row(r[3], r[4], r[5], x, y, z));
    tz[i] = raw_t(raw_point(p_curr[3 * i + 2].template slc<24>(0)) -
                  rotate_row(r[6], r[7], r[8], x, y, z));
  }
  // Threshold squared, 32 fraction bits.
  const dist2 thr2 = dist2(integer<24, false>(threshold_raw) * integer<24, false>(threshold_raw));
  lfsr32 rng = lfsr32::seeded(seed);
  int best = -1;
  raw_t bx = 0, by = 0, bz = 0;
  int needed = max_iterations;
s1_iterations:
  for (int it = 0; it < MAX_IT; ++it) {
    if (it >= needed) break;
    ++res.iterations;
    const int s = rng.below(n);
    const raw_t sx = tx[s], sy = ty[s], sz = tz[s];
    int c = 0;
  s1_count:
    for (int i = 0; i < MAXN; ++i) {
      if (i >= n) break;
      const raw_d dx = raw_d(tx[i] - sx), dy = raw_d(ty[i] - sy), dz = raw_d(tz[i] - sz);
      if (dist2(dist2(dx * dx) + dist2(dy * dy) + dist2(dz * dz)) < thr2) ++c;
    }
    if (c > best) {
      best = c;
      bx = sx;
      by = sy;
      bz = sz;
      const int table = needed_for[c];
      const int lo = table > it + 1 ? table : it + 1;
      needed = lo < max_iterations ? lo : max_iterations;
    }
  }
  // Inliers of the best sample, then the mean refinement.
s1_flags:
  for (int i = 0; i < MAXN; ++i) {
    if (i >= n) break;
    const raw_d dx = raw_d(tx[i] - bx), dy = raw_d(ty[i] - by), dz = raw_d(tz[i] - bz);
    inliers[i] = dist2(dist2(dx * dx) + dist2(dy * dy) + dist2(dz * dz)) < thr2 ? 1 : 0;
  }
s1_rounds:
  for (int round = 0; round < 3; ++round) {
    // Sum of up to 256 t_i: 27 + 8 bits.
    using sum_t = integer<36, true>;
    sum_t ax = 0, ay = 0, az = 0;
  s1_mean:
    for (int i = 0; i < MAXN; ++i) {
      if (i >= n) break;
      if (inliers[i]) {
        ax = sum_t(ax + tx[i]);
        ay = sum_t(ay + ty[i]);
        az = sum_t(az + tz[i]);
      }
    }
    const integer<9, false> cnt = integer<9, false>(best > 1 ? best : 1);
    const integer<9, false> half = integer<9, false>(cnt >> 1);
    // Mean rounded to nearest (half away from zero).
    const raw_t mx = raw_t(sum_t(ax >= sum_t(0) ? sum_t(ax + half) : sum_t(ax - half)) / cnt);
    const raw_t my = raw_t(sum_t(ay >= sum_t(0) ? sum_t(ay + half) : sum_t(ay - half)) / cnt);
    const raw_t mz = raw_t(sum_t(az >= sum_t(0) ? sum_t(az + half) : sum_t(az - half)) / cnt);
    int c = 0;
  s1_recount:
    for (int i = 0; i < MAXN; ++i) {
      if (i >= n) break;
      const raw_d dx = raw_d(tx[i] - mx), dy = raw_d(ty[i] - my), dz = raw_d(tz[i] - mz);
      const bool in = dist2(dist2(dx * dx) + dist2(dy * dy) + dist2(dz * dz)) < thr2;
      refined[i] = in ? 1 : 0;
      c += in ? 1 : 0;
    }
    if (round > 0 && c < best) break;
    best = c;
    bx = mx;
    by = my;
    bz = mz;
  s1_copy:
    for (int i = 0; i < MAXN; ++i) {
      if (i >= n) break;
      inliers[i] = refined[i];
    }
  }
  t_out[0] = static_cast<std::int32_t>(bx.to_int64());
  t_out[1] = static_cast<std::int32_t>(by.to_int64());
  t_out[2] = static_cast<std::int32_t>(bz.to_int64());
  res.inliers = best;
  res.status = best >= min_inliers ? kOk : kTooFewInliers;
  return res;
}

}  // namespace navion::kernels

NAVION_KERNEL_END
