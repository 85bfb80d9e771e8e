// Two VIO runs that must agree (the chip against the stage pipeline, the
// chip's RTL against its C simulation): counters, messages and map ids
// exactly; poses and map points within a tolerance, or bit for bit when the
// tolerance is 0. Reports the largest differences it measured.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "navion/golden/vio/pipeline.h"

namespace navion::test {

struct ResultTolerance {
  double pose = 0;  // metres and quaternion coefficients; 0: identical bits
  double map = 0;   // metres; 0: identical bits
};

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline void expect_same_trajectory(const Trajectory& a, const Trajectory& b, double tol,
                                   const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  double dp_max = 0, dq_max = 0;
  std::size_t worst = 0, differ = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].t_ns, b[k].t_ns) << what << " " << k;
    const double dp = (a[k].p - b[k].p).norm();
    const double dq = std::min((a[k].q.coeffs() - b[k].q.coeffs()).cwiseAbs().maxCoeff(),
                               (a[k].q.coeffs() + b[k].q.coeffs()).cwiseAbs().maxCoeff());
    if (dp > dp_max) {
      dp_max = dp;
      worst = k;
    }
    dq_max = std::max(dq_max, dq);
    bool same = dp <= tol && dq <= tol;
    if (tol == 0) {
      same = true;
      for (int c = 0; c < 3; ++c) same = same && same_bits(a[k].p[c], b[k].p[c]);
      for (int c = 0; c < 4; ++c) same = same && same_bits(a[k].q.coeffs()[c], b[k].q.coeffs()[c]);
    }
    if (!same && differ++ < 3)
      ADD_FAILURE() << what << " " << k << ": p (" << a[k].p.transpose() << ") against ("
                    << b[k].p.transpose() << "), " << dp << " m, " << dq
                    << " in a quaternion; tolerance " << tol;
  }
  EXPECT_EQ(differ, 0u) << what << ": poses beyond the tolerance " << tol;
  std::printf(
      "%s: %zu poses, %zu differ, largest difference %.3g m (pose %zu), %.3g in a "
      "quaternion\n",
      what, a.size(), differ, dp_max, worst, dq_max);
}

inline void expect_same_result(const golden::vio::VioResult& a, const golden::vio::VioResult& b,
                               ResultTolerance tol) {
  EXPECT_EQ(a.init_mode, b.init_mode);
  EXPECT_EQ(a.init_t_ns, b.init_t_ns);
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(a.vfe_keyframes, b.vfe_keyframes);
  EXPECT_EQ(a.be_keyframes, b.be_keyframes);
  EXPECT_EQ(a.vision_factors, b.vision_factors);
  EXPECT_EQ(a.h_nonzero_blocks, b.h_nonzero_blocks);
  EXPECT_EQ(a.landmark_status, b.landmark_status);
  EXPECT_EQ(a.resets, b.resets);
  EXPECT_EQ(a.damped_solves, b.damped_solves);
  EXPECT_EQ(a.messages, b.messages);
  std::printf("%zu frames, %zu keyframes, %zu resets, %zu damped solves, %zu messages\n", a.frames,
              a.be_keyframes, a.resets, a.damped_solves, a.messages.size());
  expect_same_trajectory(a.keyframes, b.keyframes, tol.pose, "keyframes");
  expect_same_trajectory(a.smoothed_keyframes, b.smoothed_keyframes, tol.pose,
                         "smoothed keyframes");
  expect_same_trajectory(a.tracking, b.tracking, tol.pose, "tracking");
  ASSERT_EQ(a.map.size(), b.map.size());
  double worst = 0;
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.map.size(); ++k) {
    EXPECT_EQ(a.map[k].id, b.map[k].id) << "map point " << k;
    EXPECT_EQ(a.map[k].observations, b.map[k].observations) << "map point " << k;
    const double d = (a.map[k].p_w - b.map[k].p_w).norm();
    worst = std::max(worst, d);
    bool same = d <= tol.map;
    if (tol.map == 0)
      for (int c = 0; c < 3; ++c) same = same && same_bits(a.map[k].p_w[c], b.map[k].p_w[c]);
    if (!same) ++differ;
  }
  EXPECT_EQ(differ, 0u) << "map points beyond the tolerance " << tol.map << " (largest " << worst
                        << " m)";
  std::printf("map: %zu points, %zu differ, largest difference %.3g m\n", a.map.size(), differ,
              worst);
}

}  // namespace navion::test
