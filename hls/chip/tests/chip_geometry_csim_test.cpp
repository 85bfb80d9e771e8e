// The geometry top's C simulation (navion_chip_geometry_top) against the
// golden functions it reproduces, every double compared by bit pattern
// (tolerance zero, NaNs included): PinholeRadtan::pixel_to_normalized at 1
// to 31 steps and bearing(), vfe::predict_from_rotation (golden's float
// output and the double before it), StereoRectifier::rectify_left and
// vfe::rectify_point, StereoMatcher::point_from_disparity. Cameras: the
// EuRoC pair, cam0 widened from the register map's binary32 resets, strong
// barrel and pincushion distortion, none. Points: 10,000 random in the frame
// on EuRoC cam0 (more on the others), the frame's corners and edges, far
// outside it (where Gauss-Newton does not converge), rotations that turn
// features behind the camera. A mismatch prints the first differing value of
// its tally with both bit patterns.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "geometry_cases.h"
#include "navion/golden/common/euroc.h"
#include "navion/golden/vfe/lk_tracker.h"
#include "navion/golden/vfe/rectify.h"
#include "navion/golden/vfe/stereo_match.h"

using namespace navion::test;
using navion::golden::PinholeRadtan;
namespace vfe = navion::golden::vfe;

namespace {

static_assert(static_cast<int>(vfe::StereoStatus::kValid) == kStereoValid);
static_assert(static_cast<int>(vfe::StereoStatus::kOutOfImage) == kStereoOutOfImage);
static_assert(static_cast<int>(vfe::StereoStatus::kLowTexture) == kStereoLowTexture);
static_assert(static_cast<int>(vfe::StereoStatus::kNoMatch) == kStereoNoMatch);
static_assert(static_cast<int>(vfe::StereoStatus::kTooFar) == kStereoTooFar);
static_assert(static_cast<int>(vfe::StereoStatus::kTooNear) == kStereoTooNear);
static_assert(static_cast<int>(vfe::StereoStatus::kNoRightImage) == kStereoNoRightImage);

geom_camera to_geom(const PinholeRadtan& c) {
  return {c.fu, c.fv, c.cu, c.cv, c.k1, c.k2, c.p1, c.p2};
}

PinholeRadtan with_distortion(PinholeRadtan c, double k1, double k2, double p1, double p2) {
  c.k1 = k1;
  c.k2 = k2;
  c.p1 = p1;
  c.p2 = p2;
  return c;
}

struct NamedCamera {
  std::string name;
  PinholeRadtan cam;
  int random_points;
};

std::vector<NamedCamera> cameras() {
  const PinholeRadtan cam0 = navion::golden::euroc_cam0();
  PinholeRadtan regs = cam0;
  const geom_camera r = reset_cam0();
  regs.fu = r.fu;
  regs.fv = r.fv;
  regs.cu = r.cu;
  regs.cv = r.cv;
  regs = with_distortion(regs, r.k1, r.k2, r.p1, r.p2);
  return {{"euroc cam0", cam0, 10000},
          {"euroc cam1", navion::golden::euroc_cam1(), 3000},
          {"cam0 of the register resets (binary32 widened)", regs, 3000},
          {"strong barrel", with_distortion(cam0, -0.6, 0.35, 0.01, -0.012), 3000},
          {"strong pincushion", with_distortion(cam0, 0.5, 0.45, -0.03, 0.025), 3000},
          {"no distortion", with_distortion(cam0, 0, 0, 0, 0), 1000}};
}

// Random points in the frame (half of them binary32 values, as the front
// end's feature positions), then the corners, edges, principal point and
// points far outside the frame.
std::vector<geom_point> frame_points(const PinholeRadtan& c, int n, std::mt19937_64& rng,
                                     bool float_only) {
  std::uniform_real_distribution<double> ux(-0.5, c.width - 0.5), uy(-0.5, c.height - 0.5);
  std::vector<geom_point> p;
  for (int i = 0; i < n; ++i) {
    double x = ux(rng), y = uy(rng);
    if (float_only || i % 2 == 0) {
      x = static_cast<float>(x);
      y = static_cast<float>(y);
    }
    p.push_back({x, y, 0, 0, 0});
  }
  const double w = c.width, h = c.height;
  const double special[][2] = {{0, 0},           {w - 1, 0},    {0, h - 1},
                               {w - 1, h - 1},   {w, h},        {-0.5, -0.5},
                               {w / 2, 0},       {0, h / 2},    {w - 1, h / 2},
                               {w / 2, h - 1},   {c.cu, c.cv},  {-20, -20},
                               {w + 50, h + 50}, {-300, h / 2}, {w / 2, -400},
                               {-2000, 3000},    {1e5, -1e5},   {std::nextafter(c.cu, 0.0), c.cv}};
  for (const auto& s : special)
    p.push_back({float_only ? static_cast<float>(s[0]) : s[0],
                 float_only ? static_cast<float>(s[1]) : s[1], 0, 0, 0});
  return p;
}

// The top over any number of points, in calls of kGeomMaxPoints.
GeomRun run_top(int op, const geom_params& prm, const std::vector<geom_point>& pts) {
  GeomRun all;
  all.out.assign(3 * pts.size(), 0.0);
  all.flag.assign(pts.size(), 0);
  all.sp.assign(pts.size(), geom_stereo_point{});
  for (std::size_t b = 0; b < pts.size(); b += kGeomMaxPoints) {
    const int n = static_cast<int>(std::min<std::size_t>(kGeomMaxPoints, pts.size() - b));
    GeomRun r;
    fill_pattern(r);
    r.ret = navion_chip_geometry_top(op, n, &prm, pts.data() + b, r.out.data(), r.flag.data(),
                                     r.sp.data());
    EXPECT_EQ(r.ret, n) << "op " << op;
    for (int k = 0; k < n; ++k) {
      for (int i = 0; i < 3; ++i) all.out[3 * (b + k) + i] = r.out[3 * k + i];
      all.flag[b + k] = r.flag[k];
      all.sp[b + k] = r.sp[k];
    }
  }
  return all;
}

std::string at(const std::string& what, const geom_point& p, std::size_t k) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "point %zu (%.17g, %.17g)", k, p.x, p.y);
  return what + ", " + buf;
}

geom_params params_for(const PinholeRadtan& c, int iterations) {
  geom_params prm{};
  prm.cam = to_geom(c);
  prm.iterations = iterations;
  return prm;
}

// The 2x2 solve of each Gauss-Newton step against Eigen's
// PartialPivLU<Matrix2d> (what golden calls): random matrices whose pivot
// row is either, ties of |j00| and |j10| of either sign, zero columns, a
// zero second pivot, infinities and NaNs (a NaN result matches any NaN:
// inlined into this loop, clang-16's code for the solve returns the default
// NaN 0xfff8... for some NaN operands where Eigen's returns the operand's
// 0x7ff8...).
TEST(ChipGeometryCsim, LuSolveMatchesEigenPartialPivLu) {
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> scale(-8, 8), pick(0, 9);
  const double inf = std::numeric_limits<double>::infinity(),
               nan = std::numeric_limits<double>::quiet_NaN();
  BitTally t{"lu_solve2", true};
  long swapped = 0;
  for (int i = 0; i < 200000; ++i) {
    double j[4], r[2];
    for (double& v : j) v = std::ldexp(u(rng), scale(rng));
    for (double& v : r) v = std::ldexp(u(rng), scale(rng));
    switch (pick(rng)) {
      case 0:
        j[2] = -j[0];  // tie: row 0 stays the pivot
        break;
      case 1:
        j[2] = j[0];
        break;
      case 2:
        j[0] = 0.0;  // pivot row 1
        break;
      case 3:
        j[0] = j[2] = 0.0;  // zero column: no division
        break;
      case 4:
        j[3] = j[1] * j[2] / j[0];  // second pivot (nearly) zero
        break;
      case 5:
        j[i % 4] = (i & 4) != 0 ? inf : nan;
        break;
      default:
        break;
    }
    Eigen::Matrix2d m;
    m << j[0], j[1], j[2], j[3];
    const Eigen::Vector2d g = m.lu().solve(Eigen::Vector2d(r[0], r[1]));
    double s0, s1;
    lu_solve2(j, r[0], r[1], s0, s1);
    char w[200];
    std::snprintf(w, sizeof w, "[%.17g %.17g; %.17g %.17g] \\ (%.17g, %.17g)", j[0], j[1], j[2],
                  j[3], r[0], r[1]);
    t.check(s0, g[0], std::string(w) + " s0");
    t.check(s1, g[1], std::string(w) + " s1");
    swapped += std::fabs(j[2]) > std::fabs(j[0]) ? 1 : 0;
  }
  EXPECT_GT(swapped, 50000);
  EXPECT_EQ(t.mismatches, 0) << t.mismatches << " of " << t.compared;
}

TEST(ChipGeometryCsim, PixelToNormalizedBitIdentical) {
  std::mt19937_64 rng(11);
  for (const NamedCamera& nc : cameras())
    for (int its : {20, 1, 3, 31}) {
      const int n = its == 20 ? nc.random_points : 1000;
      const auto pts = frame_points(nc.cam, n, rng, false);
      const GeomRun r = run_top(kGeomNormalize, params_for(nc.cam, its), pts);
      BitTally t{nc.name + ", " + std::to_string(its) + " steps"};
      for (std::size_t k = 0; k < pts.size(); ++k) {
        const Eigen::Vector2d g = nc.cam.pixel_to_normalized({pts[k].x, pts[k].y}, its);
        t.check(r.out[3 * k], g.x(), at("x", pts[k], k));
        t.check(r.out[3 * k + 1], g.y(), at("y", pts[k], k));
        t.check(r.out[3 * k + 2], 0.0, at("unused", pts[k], k));
        t.check_int(r.flag[k], 1, at("flag", pts[k], k));
      }
      EXPECT_EQ(t.mismatches, 0) << t.name << ": " << t.mismatches << " of " << t.compared;
    }
}

TEST(ChipGeometryCsim, BearingBitIdentical) {
  std::mt19937_64 rng(12);
  long points = 0;
  for (const NamedCamera& nc : cameras()) {
    const auto pts = frame_points(nc.cam, nc.random_points, rng, false);
    // iterations is not used by the bearing (golden's 20 steps).
    const GeomRun r = run_top(kGeomBearing, params_for(nc.cam, 1), pts);
    BitTally t{nc.name + ", bearing"};
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const Eigen::Vector3d g = nc.cam.bearing({pts[k].x, pts[k].y});
      for (int i = 0; i < 3; ++i) t.check(r.out[3 * k + i], g[i], at("b", pts[k], k));
    }
    points += static_cast<long>(pts.size());
    EXPECT_EQ(t.mismatches, 0) << t.name << ": " << t.mismatches << " of " << t.compared;
  }
  std::printf("bearing: %ld points\n", points);
}

Eigen::Matrix3d rotation(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

TEST(ChipGeometryCsim, PredictFromRotationBitIdentical) {
  std::mt19937_64 rng(13);
  std::normal_distribution<double> gyro(0.0, 0.03);
  std::uniform_real_distribution<double> any(-3.0, 3.0);
  struct Rot {
    std::string name;
    Eigen::Matrix3d R;
    bool expect_behind;
  };
  std::vector<Rot> rots = {
      {"identity", Eigen::Matrix3d::Identity(), false},
      {"gyro", rotation({gyro(rng), gyro(rng), gyro(rng)}), false},
      {"gyro 2", rotation({gyro(rng), gyro(rng), gyro(rng)}), false},
      {"yaw 80 deg", rotation({0, 80 * M_PI / 180, 0}), true},
      {"yaw 100 deg", rotation({0, 100 * M_PI / 180, 0}), true},
      {"pitch -75 deg", rotation({-75 * M_PI / 180, 0, 0}), true},
      {"turned around", rotation({0, M_PI, 0}), true},
      {"random", rotation({any(rng), any(rng), any(rng)}), false},
  };
  // A column of R whose z reaches exactly the guard's bound at the
  // principal point: z = R(2,2) = 1e-6 is kept, just above it projected.
  Eigen::Matrix3d edge = Eigen::Matrix3d::Identity();
  edge(2, 2) = 1e-6;
  rots.push_back({"z at the bound", edge, true});
  edge(2, 2) = std::nextafter(1e-6, 1.0);
  rots.push_back({"z above the bound", edge, false});
  long points = 0, kept = 0;
  for (const NamedCamera& nc : cameras())
    for (const Rot& rot : rots) {
      const auto pts = frame_points(nc.cam, nc.random_points / 5, rng, true);
      geom_params prm = params_for(nc.cam, 1);
      for (int i = 0; i < 9; ++i) prm.R_curr_prev[i] = rot.R(i / 3, i % 3);
      const GeomRun r = run_top(kGeomPredict, prm, pts);
      std::vector<cv::Point2f> prev, pred(pts.size());
      for (const geom_point& p : pts)
        prev.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
      vfe::predict_from_rotation(nc.cam, rot.R, prev, pred);
      BitTally t{nc.name + ", " + rot.name};
      long behind = 0;
      for (std::size_t k = 0; k < pts.size(); ++k) {
        const float u = static_cast<float>(r.out[3 * k]), v = static_cast<float>(r.out[3 * k + 1]);
        t.check(u, pred[k].x, at("u (float)", pts[k], k));
        t.check(v, pred[k].y, at("v (float)", pts[k], k));
        // The double before golden's rounding, from golden's own functions.
        const Eigen::Vector3d f = nc.cam.pixel_to_normalized({pts[k].x, pts[k].y}).homogeneous();
        const Eigen::Vector3d g = rot.R * f;
        const bool keep = g.z() <= 1e-6;
        const Eigen::Vector2d px = keep ? Eigen::Vector2d(pts[k].x, pts[k].y) : nc.cam.project(g);
        t.check(r.out[3 * k], px.x(), at("u", pts[k], k));
        t.check(r.out[3 * k + 1], px.y(), at("v", pts[k], k));
        t.check_int(r.flag[k], keep ? 0 : 1, at("flag", pts[k], k));
        behind += keep ? 1 : 0;
      }
      if (rot.expect_behind) {
        EXPECT_GT(behind, 0) << t.name << ": no feature turned behind the camera";
      }
      points += static_cast<long>(pts.size());
      kept += behind;
      EXPECT_EQ(t.mismatches, 0) << t.name << ": " << t.mismatches << " of " << t.compared;
    }
  std::printf("predict: %ld points, %ld behind the camera\n", points, kept);
}

TEST(ChipGeometryCsim, RectifyLeftBitIdentical) {
  std::mt19937_64 rng(14);
  const PinholeRadtan left = navion::golden::euroc_cam0(), right = navion::golden::euroc_cam1();
  for (int its : {20, 5}) {
    vfe::UrParams up;
    up.undistort_iterations = its;
    const vfe::StereoRectifier rect(left, right, up);
    const vfe::StereoRectification& sr = rect.rectification();
    geom_params prm = params_for(left, its);
    for (int i = 0; i < 9; ++i) {
      prm.rect.K_left[i] = sr.K_left(i / 3, i % 3);
      prm.rect.R_rl_c0[i] = sr.R_rl_c0(i / 3, i % 3);
    }
    prm.rect.baseline = sr.baseline;
    const auto pts = frame_points(left, 10000, rng, false);
    const GeomRun r = run_top(kGeomRectify, prm, pts);
    BitTally t{"rectify_left, " + std::to_string(its) + " steps"};
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const Eigen::Vector2d g = rect.rectify_left({pts[k].x, pts[k].y});
      t.check(r.out[3 * k], g.x(), at("u", pts[k], k));
      t.check(r.out[3 * k + 1], g.y(), at("v", pts[k], k));
      t.check_int(r.flag[k], 1, at("flag", pts[k], k));
    }
    EXPECT_EQ(t.mismatches, 0) << t.name << ": " << t.mismatches << " of " << t.compared;
  }
}

// rectify_point with full (non-camera) matrices: every product term of
// K * R and of the homogeneous product is non-zero, so the order of each
// sum shows.
TEST(ChipGeometryCsim, RectifyPointGeneralMatricesBitIdentical) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const NamedCamera& nc : cameras())
    for (int its : {31, 1}) {
      Eigen::Matrix3d K, R;
      for (int i = 0; i < 9; ++i) {
        K(i / 3, i % 3) = 300.0 * u(rng);
        R(i / 3, i % 3) = u(rng);
      }
      geom_params prm = params_for(nc.cam, its);
      for (int i = 0; i < 9; ++i) {
        prm.rect.K_left[i] = K(i / 3, i % 3);
        prm.rect.R_rl_c0[i] = R(i / 3, i % 3);
      }
      const auto pts = frame_points(nc.cam, 1000, rng, false);
      const GeomRun r = run_top(kGeomRectify, prm, pts);
      BitTally t{nc.name + ", rectify_point " + std::to_string(its) + " steps"};
      for (std::size_t k = 0; k < pts.size(); ++k) {
        const Eigen::Vector2d g = vfe::rectify_point(nc.cam, R, K, {pts[k].x, pts[k].y}, its);
        t.check(r.out[3 * k], g.x(), at("u", pts[k], k));
        t.check(r.out[3 * k + 1], g.y(), at("v", pts[k], k));
      }
      EXPECT_EQ(t.mismatches, 0) << t.name << ": " << t.mismatches << " of " << t.compared;
    }
}

vfe::StereoRectification golden_rect(const geom_rectification& g) {
  vfe::StereoRectification r;
  for (int i = 0; i < 9; ++i) {
    r.K_left(i / 3, i % 3) = g.K_left[i];
    r.K_right(i / 3, i % 3) = g.K_left[i];
    r.R_rl_c0(i / 3, i % 3) = g.R_rl_c0[i];
    r.R_rr_c1(i / 3, i % 3) = g.R_rl_c0[i];
  }
  r.baseline = g.baseline;
  return r;
}

TEST(ChipGeometryCsim, PointFromDisparityBitIdentical) {
  std::mt19937_64 rng(16);
  const vfe::StereoRectifier er(navion::golden::euroc_cam0(), navion::golden::euroc_cam1(),
                                vfe::UrParams{});
  geom_params from_golden{};
  for (int i = 0; i < 9; ++i) {
    from_golden.rect.K_left[i] = er.rectification().K_left(i / 3, i % 3);
    from_golden.rect.R_rl_c0[i] = er.rectification().R_rl_c0(i / 3, i % 3);
  }
  from_golden.rect.baseline = er.rectification().baseline;
  geom_params from_regs{};
  from_regs.rect = reset_rectification();
  struct Case {
    std::string name;
    geom_params prm;
    vfe::StereoRectification rect;
  };
  const std::vector<Case> cases = {{"euroc rectification", from_golden, er.rectification()},
                                   {"register resets", from_regs, golden_rect(from_regs.rect)}};
  std::uniform_real_distribution<double> ux(0.0, 751.0), uy(0.0, 479.0), ud(0.0, 370.0);
  std::uniform_int_distribution<int> shift(-2, 2), status(0, 6);
  const double specials[] = {0.0,
                             -0.0,
                             -1.5,
                             1e-300,
                             5e-324,
                             0.25,
                             1e300,
                             std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN()};
  for (const Case& c : cases) {
    std::vector<geom_point> pts;
    for (int i = 0; i < 5000; ++i) {
      const int s = i < 3500 ? kStereoValid : status(rng);
      pts.push_back({ux(rng), uy(rng), ud(rng), shift(rng), s});
    }
    for (double d : specials)
      for (int s = 0; s <= 6; ++s) pts.push_back({ux(rng), uy(rng), d, shift(rng), s});
    const GeomRun r = run_top(kGeomStereo, c.prm, pts);
    const vfe::StereoMatcher sm(vfe::SmParams{}, c.rect);
    BitTally t{c.name + ", point_from_disparity"};
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const vfe::StereoPoint g =
          sm.point_from_disparity({pts[k].x, pts[k].y}, pts[k].disparity, pts[k].row_shift,
                                  static_cast<vfe::StereoStatus>(pts[k].status));
      const geom_stereo_point& o = r.sp[k];
      const std::string w = at("d " + std::to_string(pts[k].disparity), pts[k], k);
      t.check_int(o.status, static_cast<int>(g.status), w + " status");
      t.check_int(r.flag[k], static_cast<int>(g.status), w + " flag");
      for (int i = 0; i < 2; ++i) {
        t.check(o.left_rect[i], g.left_rect[i], w + " left_rect");
        t.check(o.right_rect[i], g.right_rect[i], w + " right_rect");
      }
      t.check(o.disparity, g.disparity, w + " disparity");
      t.check(o.depth, g.depth, w + " depth");
      for (int i = 0; i < 3; ++i) t.check(o.p_c0[i], g.p_c0[i], w + " p_c0");
      EXPECT_EQ(g.mean_ssd, 0.0);
    }
    EXPECT_EQ(t.mismatches, 0) << t.name << ": " << t.mismatches << " of " << t.compared;
  }
}

TEST(ChipGeometryCsim, RejectsUnknownOpAndPointCount) {
  const geom_params prm = params_for(navion::golden::euroc_cam0(), 20);
  const std::vector<geom_point> pts(kGeomMaxPoints + 1, geom_point{100, 100, 10, 0, 0});
  struct Bad {
    int op, n;
  };
  for (const Bad b :
       {Bad{-1, 10}, Bad{5, 10}, Bad{kGeomNormalize, -1}, Bad{kGeomStereo, kGeomMaxPoints + 1}}) {
    GeomRun r, before;
    fill_pattern(r);
    fill_pattern(before);
    const int ret = navion_chip_geometry_top(b.op, b.n, &prm, pts.data(), r.out.data(),
                                             r.flag.data(), r.sp.data());
    EXPECT_EQ(ret, 0) << "op " << b.op << " n " << b.n;
    EXPECT_EQ(std::memcmp(r.out.data(), before.out.data(), r.out.size() * sizeof(double)), 0);
    EXPECT_EQ(r.flag, before.flag);
    EXPECT_EQ(std::memcmp(static_cast<const void*>(r.sp.data()),
                          static_cast<const void*>(before.sp.data()),
                          r.sp.size() * sizeof(geom_stereo_point)),
              0);
  }
}

}  // namespace
