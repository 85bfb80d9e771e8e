// Stage selection (golden | csim | rtl per stage): parsing of the YAML
// stages section and of the command-line forms, the registry's errors, the
// adapters' checks of the configuration against the tops' sizes, and two
// adapters against independent references: stage fc (the plain-integer
// block coder against the compression kernel, every word) and stage gv
// (the GV kernels against golden's RANSAC on a synthetic scene).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

#include <opencv2/imgproc.hpp>

#include "kernel_stages.h"
#include "navion/golden/common/yaml_params.h"
#include "navion/golden/vfe/frontend.h"
#include "navion/golden/vio/config.h"
#include "navion/stages/registry.h"

namespace {

using namespace navion;
using golden::vio::StageSelection;

// The message of the exception `f` throws (empty if none).
template <class E, class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

std::filesystem::path write_yaml(const std::string& name, const std::string& text) {
  auto p = std::filesystem::temp_directory_path() /
           ("navion_stages_" + std::to_string(::getpid()) + "_" + name + ".yaml");
  std::ofstream(p) << text;
  return p;
}

golden::PinholeRadtan camera(int w = 752, int h = 480, double baseline = 0.0) {
  golden::PinholeRadtan c;
  c.width = w;
  c.height = h;
  c.fu = c.fv = 458.0;
  c.cu = w / 2.0;
  c.cv = h / 2.0;
  c.T_b_c = Eigen::Isometry3d::Identity();
  c.T_b_c.translation() = Eigen::Vector3d(baseline, 0, 0);
  return c;
}

TEST(StageSelection, DefaultsAreGoldenAndAssignmentsParse) {
  StageSelection s;
  StageSelection::fields(
      s, [](const char* name, const std::string& v) { EXPECT_EQ(v, "golden") << name; });
  EXPECT_TRUE(stages::all_golden(s));
  s.set_from_assignment("ft=csim");
  s.set_from_assignment("sm=rtl");
  EXPECT_EQ(s.ft, "csim");
  EXPECT_EQ(s.sm, "rtl");
  EXPECT_EQ(s.get("fd"), "golden");
  s.set_vfe("csim");
  for (const char* st : StageSelection::kVfeStages) EXPECT_EQ(s.get(st), "csim") << st;
  EXPECT_EQ(s.ife, "golden") << "--vfe leaves the IMU front end alone";
  EXPECT_EQ(s.be, "golden");
  EXPECT_FALSE(stages::all_golden(s));
}

TEST(StageSelection, BadAssignmentsNameTheStageOrValue) {
  StageSelection s;
  const auto msg = [&](const std::string& a) {
    return error_of<std::invalid_argument>([&] { s.set_from_assignment(a); });
  };
  EXPECT_NE(msg("xx=csim").find("unknown stage 'xx'"), std::string::npos) << msg("xx=csim");
  EXPECT_NE(msg("ft=fpga").find("stage 'ft': unknown implementation 'fpga'"), std::string::npos)
      << msg("ft=fpga");
  EXPECT_NE(msg("ft").find("not of the form STAGE=IMPLEMENTATION"), std::string::npos);
  EXPECT_NE(msg("=csim").find("not of the form"), std::string::npos);
  EXPECT_NE(msg("ft=").find("not of the form"), std::string::npos);
  EXPECT_NE(error_of<std::invalid_argument>([&] { s.set_vfe("gold"); }).find("'gold'"),
            std::string::npos);
  EXPECT_TRUE(stages::all_golden(s)) << "a failed assignment changes nothing";
}

TEST(StageSelection, YamlSectionLoadsAndRejectsBadValuesWithTheLine) {
  const auto good = write_yaml("good", "stages:\n  ft: csim\n  gv: rtl\n");
  const golden::vio::VioConfig c = golden::vio::load_vio_config(good.string());
  EXPECT_EQ(c.stages.ft, "csim");
  EXPECT_EQ(c.stages.gv, "rtl");
  EXPECT_EQ(c.stages.sm, "golden");

  const auto bad = write_yaml("bad", "vio:\n  init: auto\nstages:\n  ft: csim\n  sm: verilog\n");
  const std::string e =
      error_of<golden::ParamError>([&] { golden::vio::load_vio_config(bad.string()); });
  EXPECT_NE(e.find("stages.sm"), std::string::npos) << e;
  EXPECT_NE(e.find("golden, csim, rtl or oracle"), std::string::npos) << e;
  EXPECT_NE(e.find(bad.string()), std::string::npos) << e;

  const auto unknown = write_yaml("unknown", "stages:\n  ftt: csim\n");
  const std::string u =
      error_of<golden::ParamError>([&] { golden::vio::load_vio_config(unknown.string()); });
  EXPECT_NE(u.find("ftt"), std::string::npos) << u;
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
  std::filesystem::remove(unknown);
}

TEST(StageRegistry, AvailabilityAndErrors) {
  for (const char* s : {"ft", "fd", "ur", "sm", "gv", "fc", "ife", "be"})
    EXPECT_TRUE(stages::available(s, "golden")) << s;
  for (const char* s : StageSelection::kVfeStages) EXPECT_TRUE(stages::available(s, "csim")) << s;
  EXPECT_TRUE(stages::available("be", "csim"));
  EXPECT_TRUE(stages::available("ife", "csim"));

  StageSelection s;
  EXPECT_FALSE(stages::make_vfe_stages(s)) << "all golden: no factory";
  s.be = "rtl";
  if (stages::available("be", "rtl")) {
    EXPECT_NO_THROW(stages::make_vfe_stages(s));
    EXPECT_TRUE(stages::make_pipeline_stages(s).be);
  } else {
    const std::string be = error_of<stages::StageError>([&] { stages::make_vfe_stages(s); });
    EXPECT_NE(
        be.find(
            "stage be=rtl: this navion was built without the BE tops' RTL models; reconfigure with "
            "-DNAVION_BE_WINDOW_RTL=ON"),
        std::string::npos)
        << be;
  }

  StageSelection r;
  r.ft = "rtl";
  const std::string ft = error_of<stages::StageError>([&] { stages::make_vfe_stages(r); });
  if (stages::available("ft", "rtl")) {
    EXPECT_EQ(ft, "");
  } else {
    EXPECT_NE(ft.find("stage ft=rtl: this navion was built without RTL stages; reconfigure with "
                      "-DNAVION_RTL_STAGES=ON"),
              std::string::npos)
        << ft;
  }
  std::printf("[ measured ] stages built in:");
  for (const auto& a : stages::available_list()) std::printf(" %s", a.c_str());
  std::printf("\n");
}

TEST(StageRegistry, AdaptersCheckTheConfigurationAgainstTheTops) {
  StageSelection s;
  s.set_vfe("csim");
  const auto factory = stages::make_vfe_stages(s);
  golden::vfe::VfeParams p;
  p.keyframe.stereo = false;
  const auto cam = camera();
  EXPECT_NO_THROW(golden::vfe::VisionFrontEnd(p, cam, cam, factory));

  golden::vfe::VfeParams w = p;
  w.ft.window = 11;
  const std::string e =
      error_of<stages::StageError>([&] { golden::vfe::VisionFrontEnd(w, cam, cam, factory); });
  EXPECT_NE(e.find("stage ft=csim: ft.window must be 15"), std::string::npos) << e;

  golden::vfe::VfeParams g = p;
  g.fd.grid_cols = 8;
  const std::string gf =
      error_of<stages::StageError>([&] { golden::vfe::VisionFrontEnd(g, cam, cam, factory); });
  EXPECT_NE(gf.find("stage fd=csim: fd.grid_cols"), std::string::npos) << gf;

  const auto small = camera(640, 480);
  const std::string f =
      error_of<stages::StageError>([&] { golden::vfe::VisionFrontEnd(p, small, small, factory); });
  EXPECT_NE(f.find("frames must be 752x480, the sequence's are 640x480"), std::string::npos) << f;
}

// The kernel FT through the stage interface on a shifted texture: every
// feature is found at the shift (a truth the kernel never sees), and golden
// FT through the same interface agrees.
TEST(StageAdapters, CsimFtTracksAKnownShift) {
  cv::Mat base(480 + 16, 752 + 16, CV_8UC1);
  cv::RNG rng(5);
  rng.fill(base, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(base, base, cv::Size(0, 0), 2.0);
  cv::normalize(base, base, 0, 255, cv::NORM_MINMAX);
  const cv::Mat a = base(cv::Rect(8, 8, 752, 480)).clone();
  const cv::Mat b = base(cv::Rect(5, 6, 752, 480)).clone();  // content moves by (+3, +2)
  StageSelection s;
  s.ft = "csim";
  golden::vfe::VfeParams p;
  p.keyframe.stereo = false;
  const auto cam = camera();
  const golden::vfe::StageContext ctx{p, cam, cam, nullptr};
  const auto csim = stages::make_vfe_stages(s)(ctx).ft;
  const auto gold = golden::vfe::golden_ft(ctx);
  std::vector<cv::Point2f> prev;
  for (int i = 0; i < 60; ++i) prev.emplace_back(60.f + 10.f * i, 100.f + 4.f * (i % 20));
  std::vector<cv::Point2f> nk(prev), ng(prev);
  std::vector<golden::vfe::TrackInfo> ik(prev.size()), ig(prev.size());
  csim->new_frame(a);
  csim->new_frame(b);
  gold->new_frame(a);
  gold->new_frame(b);
  csim->track(prev, nk, ik);
  gold->track(prev, ng, ig);
  double worst_truth = 0, worst_golden = 0;
  std::vector<double> errors;
  int both = 0;
  for (std::size_t i = 0; i < prev.size(); ++i) {
    if (ik[i].status != golden::vfe::TrackStatus::kTracked ||
        ig[i].status != golden::vfe::TrackStatus::kTracked)
      continue;
    ++both;
    const double e = std::hypot(nk[i].x - prev[i].x - 3, nk[i].y - prev[i].y - 2);
    errors.push_back(e);
    worst_truth = std::max(worst_truth, e);
    worst_golden = std::max<double>(worst_golden, std::hypot(nk[i].x - ng[i].x, nk[i].y - ng[i].y));
  }
  std::sort(errors.begin(), errors.end());
  const double median = errors.empty() ? 1e9 : errors[errors.size() / 2];
  std::printf(
      "[ measured ] csim FT on a (3, 2) px shift: %d of %zu tracked by both, median %.4f px, "
      "worst %.4f px from the truth, worst %.4f px from golden\n",
      both, prev.size(), median, worst_truth, worst_golden);
  // The photometric check (max_residual) sees the compression error on a
  // few high-contrast windows: at least 90 % must be tracked by both.
  EXPECT_GE(both, 54);
  // Level 0 is compressed (4x4 blocks, 5-bit levels; a shift that is not a
  // multiple of 4 puts different content in every block): median 0.3 px,
  // every feature within 0.5 px of the truth and of golden on the raw frames
  // (lk_track.md measures 0.24 px median against golden on rendered frames).
  EXPECT_LT(median, 0.3);
  EXPECT_LT(worst_truth, 0.5);
  EXPECT_LT(worst_golden, 0.5);
  EXPECT_EQ(csim->stats().implementation, "csim");
  EXPECT_EQ(csim->stats().calls, 2u);
}

// Stage fc: the plain-integer block coder (golden, written from the format's
// description) and the compression kernel (csim) give the same words.
TEST(StageAdapters, GoldenFcEqualsTheCompressionKernel) {
  cv::Mat img(480, 752, CV_8UC1);
  cv::RNG rng(3);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  img(cv::Rect(0, 0, 200, 120)).setTo(77);                    // flat blocks
  for (int c = 300; c < 752; ++c) img.col(c).setTo(c % 256);  // ramps
  const auto g = stages::make_fc_golden();
  const auto k = stages::make_fc_csim();
  std::vector<stages::word> wg, wk;
  g->compress(img, wg);
  k->compress(img, wk);
  ASSERT_EQ(wg.size(), static_cast<std::size_t>(stages::kWords));
  ASSERT_EQ(wk.size(), wg.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < wg.size(); ++i) differ += !(wg[i] == wk[i]);
  EXPECT_EQ(differ, 0u) << "of " << wg.size() << " words";
}

// GV through the stage interface: the csim adapter (fixed-point bearings,
// points, rotation, the host's iteration table) gives golden's status,
// iteration count and stereo inlier flags on a scene with 30 % outliers.
TEST(StageAdapters, CsimGvMatchesGoldenRansac) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.03, Eigen::Vector3d(0.2, 1, 0.1).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.2, -0.05, 0.3);
  std::vector<Eigen::Vector3d> pa, pb, fa, fb;
  for (int i = 0; i < 150; ++i) {
    const Eigen::Vector3d p(3 * u(rng), 2 * u(rng), 4 + 3 * (u(rng) + 1));
    Eigen::Vector3d q = R * p + t;
    if (i % 10 < 3) q = Eigen::Vector3d(3 * u(rng), 2 * u(rng), 4 + 3 * (u(rng) + 1));
    pa.push_back(p);
    pb.push_back(q);
    fa.push_back(p.normalized());
    fb.push_back(q.normalized());
  }
  StageSelection s;
  s.gv = "csim";
  golden::vfe::VfeParams p;
  p.keyframe.stereo = false;
  const auto cam = camera();
  const golden::vfe::StageContext ctx{p, cam, cam, nullptr};
  const auto csim = stages::make_vfe_stages(s)(ctx).gv;
  const auto gold = golden::vfe::golden_gv(ctx);
  const auto ks = csim->stereo(pa, pb, R), gs = gold->stereo(pa, pb, R);
  EXPECT_EQ(ks.status, gs.status);
  EXPECT_EQ(ks.iterations, gs.iterations);
  EXPECT_EQ(ks.inliers, gs.inliers) << "stereo inlier flags";
  EXPECT_LT((ks.translation - gs.translation).norm(), 1e-3);
  const auto km = csim->mono(fa, fb, R), gm = gold->mono(fa, fb, R);
  EXPECT_EQ(km.status, gm.status);
  EXPECT_EQ(km.iterations, gm.iterations);
  int diff = 0;
  for (std::size_t i = 0; i < km.inliers.size(); ++i) diff += km.inliers[i] != gm.inliers[i];
  EXPECT_LE(diff, 2) << "mono inlier flags (the fixed-point threshold is within 1 %)";
  const double deg =
      std::acos(std::clamp(km.translation.dot(gm.translation), -1.0, 1.0)) * 180 / M_PI;
  EXPECT_LT(deg, 0.1) << "mono direction, degrees";
  std::printf(
      "[ measured ] csim GV: stereo t %.2e m from golden, mono %d flags differ, direction "
      "%.4f deg\n",
      (ks.translation - gs.translation).norm(), diff, deg);
}

}  // namespace
