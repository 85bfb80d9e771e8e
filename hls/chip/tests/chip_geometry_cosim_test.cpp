// The geometry top's RTL (rtl_gen's Verilog of navion_chip_geometry_top,
// Verilated) against the same top compiled natively, on the calibration of
// the register map's resets (binary32 widened) and on a strongly distorted
// camera: every op on a call of kGeomMaxPoints points (random in the frame,
// its corners, far outside it, rotations that turn features behind the
// camera, every stereo status with special disparities), every output word
// compared by bit pattern (NaNs included; the words a call does not write
// must keep their pattern on both sides). Prints the clock cycles per call
// and per point of each op.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "chip_geometry_rtl.h"
#include "geometry_cases.h"

using namespace navion::test;

namespace {

constexpr int kWidth = 752, kHeight = 480;

std::vector<geom_point> points(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> ux(-0.5, kWidth - 0.5), uy(-0.5, kHeight - 0.5),
      ud(0.0, 370.0);
  std::uniform_int_distribution<int> shift(-2, 2), status(0, 6);
  const double w = kWidth, h = kHeight;
  const double special[][2] = {{0, 0},     {w - 1, 0},       {0, h - 1},    {w - 1, h - 1}, {w, h},
                               {-20, -20}, {w + 50, h + 50}, {-2000, 3000}, {1e5, -1e5}};
  const double disparities[] = {0.0,
                                -0.0,
                                -1.5,
                                1e-300,
                                0.25,
                                1e300,
                                std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN()};
  std::vector<geom_point> p;
  for (const auto& s : special) p.push_back({s[0], s[1], 10.0, 0, kStereoValid});
  for (int i = 0; i < 8 * 7; ++i)
    p.push_back({ux(rng), uy(rng), disparities[i % 8], shift(rng), i / 8});
  while (static_cast<int>(p.size()) < kGeomMaxPoints) {
    const int s = p.size() % 4 == 0 ? status(rng) : kStereoValid;
    p.push_back({static_cast<float>(ux(rng)), static_cast<float>(uy(rng)), ud(rng), shift(rng), s});
  }
  return p;
}

struct Case {
  std::string name;
  geom_params prm;
};

std::vector<Case> cases() {
  geom_params regs{};
  regs.cam = reset_cam0();
  regs.rect = reset_rectification();
  regs.iterations = 20;
  // A gyro-sized rotation (about 0.05 rad about a tilted axis).
  const double R_small[9] = {0.99875,  -0.03490, 0.03577, 0.03553, 0.99925,
                             -0.01690, -0.03515, 0.01815, 0.99922};
  for (int i = 0; i < 9; ++i) regs.R_curr_prev[i] = R_small[i];
  geom_params strong = regs;
  strong.cam.k1 = -0.6;
  strong.cam.k2 = 0.35;
  strong.cam.p1 = 0.01;
  strong.cam.p2 = -0.012;
  strong.iterations = 31;
  // Yaw by 100 degrees: the features of one side turn behind the camera.
  const double c = std::cos(100 * M_PI / 180), s = std::sin(100 * M_PI / 180);
  const double R_yaw[9] = {c, 0, s, 0, 1, 0, -s, 0, c};
  for (int i = 0; i < 9; ++i) strong.R_curr_prev[i] = R_yaw[i];
  geom_params few = regs;
  few.iterations = 2;
  return {{"register resets", regs},
          {"strong distortion, yaw 100 deg", strong},
          {"register resets, 2 steps", few}};
}

int compare(const GeomRun& c, const GeomRun& r, BitTally& t) {
  t.check_int(r.ret, c.ret, "return");
  for (int k = 0; k < kGeomMaxPoints; ++k) {
    const std::string w = "point " + std::to_string(k);
    for (int i = 0; i < 3; ++i) t.check(r.out[3 * k + i], c.out[3 * k + i], w + " out");
    t.check_int(r.flag[k], c.flag[k], w + " flag");
    const geom_stereo_point &a = r.sp[k], &b = c.sp[k];
    t.check_int(a.status, b.status, w + " status");
    for (int i = 0; i < 2; ++i) {
      t.check(a.left_rect[i], b.left_rect[i], w + " left_rect");
      t.check(a.right_rect[i], b.right_rect[i], w + " right_rect");
    }
    t.check(a.disparity, b.disparity, w + " disparity");
    t.check(a.depth, b.depth, w + " depth");
    for (int i = 0; i < 3; ++i) t.check(a.p_c0[i], b.p_c0[i], w + " p_c0");
  }
  return static_cast<int>(t.mismatches);
}

TEST(ChipGeometryCosim, EveryOpBitExact) {
  std::mt19937_64 rng(21);
  const char* names[] = {"normalize", "bearing", "predict", "rectify", "stereo"};
  for (const Case& cs : cases()) {
    const std::vector<geom_point> pts = points(rng);
    for (int op = kGeomNormalize; op <= kGeomStereo; ++op) {
      GeomRun c, r;
      fill_pattern(c);
      fill_pattern(r);
      c.ret = navion_chip_geometry_top(op, kGeomMaxPoints, &cs.prm, pts.data(), c.out.data(),
                                       c.flag.data(), c.sp.data());
      r.ret = rtl::navion_chip_geometry_top(op, kGeomMaxPoints, &cs.prm, pts.data(), r.out.data(),
                                            r.flag.data(), r.sp.data());
      const auto cycles = rtl::navion_chip_geometry_top_cycles();
      BitTally t{cs.name + ", " + names[op]};
      EXPECT_EQ(compare(c, r, t), 0) << t.name << ": " << t.mismatches << " of " << t.compared;
      EXPECT_EQ(c.ret, kGeomMaxPoints);
      int kept = 0;
      for (int k = 0; k < kGeomMaxPoints; ++k) kept += op == kGeomPredict && c.flag[k] == 0;
      std::printf("%-34s %-9s %d points: %llu cycles, %.1f per point%s\n", cs.name.c_str(),
                  names[op], kGeomMaxPoints, static_cast<unsigned long long>(cycles),
                  static_cast<double>(cycles) / kGeomMaxPoints,
                  op == kGeomPredict ? (", " + std::to_string(kept) + " kept").c_str() : "");
    }
  }
}

TEST(ChipGeometryCosim, ShortAndRejectedCallsBitExact) {
  std::mt19937_64 rng(22);
  const geom_params prm = cases()[0].prm;
  const std::vector<geom_point> pts = points(rng);
  struct Call {
    int op, n;
  };
  for (const Call x :
       {Call{kGeomRectify, 1}, Call{kGeomStereo, 7}, Call{kGeomBearing, 0}, Call{-1, 5}, Call{5, 5},
        Call{kGeomPredict, kGeomMaxPoints + 1}, Call{kGeomNormalize, -3}}) {
    GeomRun c, r;
    fill_pattern(c);
    fill_pattern(r);
    c.ret = navion_chip_geometry_top(x.op, x.n, &prm, pts.data(), c.out.data(), c.flag.data(),
                                     c.sp.data());
    r.ret = rtl::navion_chip_geometry_top(x.op, x.n, &prm, pts.data(), r.out.data(), r.flag.data(),
                                          r.sp.data());
    BitTally t{"op " + std::to_string(x.op) + " n " + std::to_string(x.n)};
    EXPECT_EQ(compare(c, r, t), 0) << t.name << ": " << t.mismatches << " of " << t.compared;
    std::printf("%s: returns %d, %llu cycles\n", t.name.c_str(), c.ret,
                static_cast<unsigned long long>(rtl::navion_chip_geometry_top_cycles()));
  }
}

}  // namespace
