// Evaluation: alignment recovers known transforms, known errors give known ATE / RPE.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <future>
#include <limits>

#include "navion/eval/metrics.h"
#include "navion/eval/plot.h"
#include "navion/synth/random.h"
#include "test_util.h"

namespace navion::eval {
namespace {

Eigen::Quaterniond random_rotation(synth::Rng& rng) {
  return Eigen::Quaterniond(
      Eigen::Vector4d(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized());
}

// A curvy 3D ground truth at 20 Hz.
Trajectory curvy(std::size_t n = 400) {
  Trajectory t;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = 0.05 * static_cast<double>(i);
    Pose p;
    p.t_ns = 1403636579763555584 + static_cast<std::int64_t>(i) * 50000000;
    p.p = Eigen::Vector3d(2 * std::sin(0.3 * s), 1.5 * std::cos(0.21 * s),
                          1 + 0.3 * std::sin(0.5 * s));
    p.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * s, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.1 * std::sin(s), Eigen::Vector3d::UnitX()));
    t.push_back(p);
  }
  return t;
}

Trajectory transformed(const Trajectory& in, const Eigen::Quaterniond& q, const Eigen::Vector3d& t,
                       double s) {
  Trajectory out = in;
  for (Pose& p : out) {
    p.p = s * (q * p.p) + t;
    p.q = q * p.q;
  }
  return out;
}

TEST(EvalAlign, UmeyamaRecoversRandomSe3AndSim3) {
  synth::Rng rng(17);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix3Xd gt(3, 50);
    for (int i = 0; i < 50; ++i)
      gt.col(i) = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()) * 3;
    const Eigen::Matrix3d R = random_rotation(rng).toRotationMatrix();
    const Eigen::Vector3d t(rng.normal(), rng.normal(), rng.normal());
    const double s = std::exp(rng.uniform(-1, 1));
    // est = (gt - t) mapped back by the inverse similarity, so that gt = s R est + t.
    const Eigen::Matrix3Xd est = (R.transpose() * (gt.colwise() - t)) / s;
    const Similarity sim = umeyama(est, gt, true);
    EXPECT_LT((sim.R - R).norm(), 1e-10);
    EXPECT_LT((sim.t - t).norm(), 1e-10);
    EXPECT_NEAR(sim.s, s, 1e-10);
    // Independent reference: Eigen's implementation.
    const Eigen::Matrix4d ref = Eigen::umeyama(est, gt, true);
    EXPECT_LT((ref.topLeftCorner<3, 3>() - sim.s * sim.R).norm(), 1e-9);
    const Eigen::Matrix3Xd est_rigid = R.transpose() * (gt.colwise() - t);
    const Similarity rigid = umeyama(est_rigid, gt, false);
    EXPECT_LT((rigid.R - R).norm(), 1e-10);
    EXPECT_LT((rigid.t - t).norm(), 1e-10);
    EXPECT_EQ(rigid.s, 1.0);
  }
}

TEST(EvalAlign, PositionYawRecoversYawAndTranslation) {
  synth::Rng rng(3);
  const Trajectory gt = curvy();
  for (int trial = 0; trial < 10; ++trial) {
    const double yaw = rng.uniform(-M_PI, M_PI);
    const Eigen::Vector3d t(rng.normal(), rng.normal(), rng.normal());
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    const Trajectory est =
        transformed(gt, q.conjugate(), -(q.conjugate() * t), 1.0);  // gt = q est + t
    EvalOptions opt;
    opt.alignment = Alignment::kPosYaw;
    const Metrics m = evaluate(est, gt, opt);
    EXPECT_LT(m.ate_rmse_m, 1e-10);
    EXPECT_LT(m.ate_rot_rmse_deg, 1e-8);
    EXPECT_LT((m.transform.R - q.toRotationMatrix()).norm(), 1e-10);
  }
}

TEST(EvalEvaluate, AlignedTransformGivesZeroError) {
  synth::Rng rng(8);
  const Trajectory gt = curvy();
  const Eigen::Quaterniond q = random_rotation(rng);
  const Trajectory se3 = transformed(gt, q, Eigen::Vector3d(3, -2, 1), 1.0);
  const Trajectory sim3 = transformed(gt, q, Eigen::Vector3d(3, -2, 1), 0.37);
  EvalOptions opt;
  EXPECT_LT(evaluate(se3, gt, opt).ate_rmse_m, 1e-10);
  opt.alignment = Alignment::kSim3;
  const Metrics m = evaluate(sim3, gt, opt);
  EXPECT_LT(m.ate_rmse_m, 1e-10);
  EXPECT_NEAR(m.transform.s, 1 / 0.37, 1e-10);
  EXPECT_LT(m.rpe_trans_mean_pct, 1e-8);
  EXPECT_LT(m.rpe_rot_mean_deg, 1e-6);
  // Without scale, the scaled trajectory keeps an error.
  opt.alignment = Alignment::kSE3;
  EXPECT_GT(evaluate(sim3, gt, opt).ate_rmse_m, 0.1);
}

TEST(EvalEvaluate, KnownNoiseGivesKnownAte) {
  synth::Rng rng(2);
  const Trajectory gt = curvy(2000);
  Trajectory est = gt;
  const double sigma = 0.05;
  for (Pose& p : est)
    p.p += sigma * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
  EvalOptions opt;
  opt.alignment = Alignment::kNone;
  const Metrics m = evaluate(est, gt, opt);
  EXPECT_NEAR(m.ate_rmse_m, sigma, 1e-12);  // every error has norm sigma exactly
  EXPECT_NEAR(m.ate_max_m, sigma, 1e-12);
  EXPECT_NEAR(m.ate_std_m, 0.0, 1e-6);
  EXPECT_NEAR(m.normalized_error_pct, 100 * sigma / path_length(gt), 1e-10);
  opt.alignment = Alignment::kSE3;
  const Metrics a = evaluate(est, gt, opt);  // alignment absorbs a little of zero-mean noise
  EXPECT_LE(a.ate_rmse_m, sigma + 1e-12);
  EXPECT_GT(a.ate_rmse_m, 0.99 * sigma);
}

TEST(EvalEvaluate, RelativeErrorOfScaleDriftAndYawDrift) {
  // Straight line along x at 1 m/s, samples every 0.1 m.
  Trajectory gt;
  for (int i = 0; i <= 1000; ++i)
    gt.push_back({static_cast<std::int64_t>(i) * 100000000,
                  {0.1 * i, 0, 1},
                  Eigen::Quaterniond::Identity()});
  Trajectory scaled = gt;
  for (Pose& p : scaled) p.p.x() *= 1.02;
  const std::vector<RelativeError> r = relative_errors(scaled, gt, {10.05, 50.05}, path_length(gt));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].pairs, 1001u - 101u);  // pairs i, i + 101 (10.1 m is the first >= 10.05 m)
  EXPECT_NEAR(r[0].trans_mean_pct, 2.0, 1e-9);
  EXPECT_NEAR(r[0].trans_mean_m, 0.02 * 10.1, 1e-9);
  EXPECT_NEAR(r[1].trans_mean_pct, 2.0, 1e-9);
  EXPECT_NEAR(r[0].rot_mean_deg, 0.0, 1e-9);
  Trajectory yawed = gt;
  const double rate = 0.001;  // rad per second of heading drift
  for (Pose& p : yawed) {
    p.q = Eigen::Quaterniond(
        Eigen::AngleAxisd(rate * 1e-9 * static_cast<double>(p.t_ns), Eigen::Vector3d::UnitZ()));
  }
  const std::vector<RelativeError> y = relative_errors(yawed, gt, {10.05}, path_length(gt));
  EXPECT_NEAR(y[0].rot_mean_deg, rate * 10.1 * 180 / M_PI, 1e-9);
  EXPECT_NEAR(y[0].rot_rmse_deg, rate * 10.1 * 180 / M_PI, 1e-9);
  // Metrics use 10..50 % of the path: a 1000 m path in the same geometry.
  EvalOptions opt;
  opt.alignment = Alignment::kNone;
  const Metrics m = evaluate(scaled, gt, opt);
  ASSERT_EQ(m.rpe.size(), 5u);
  EXPECT_NEAR(m.rpe[2].distance_m, 30.0, 1e-9);
  EXPECT_NEAR(m.rpe_trans_mean_pct, 2.0, 1e-9);
  EXPECT_NEAR(m.path_length_m, 100.0, 1e-9);
}

TEST(EvalAssociate, InterpolatesBetweenStampsAndHonoursLimits) {
  Trajectory gt;
  for (int i = 0; i <= 200; ++i)
    gt.push_back(
        {static_cast<std::int64_t>(i) * 5000000, {0.01 * i, 0, 0}, Eigen::Quaterniond::Identity()});
  Trajectory est;
  for (int i = 0; i < 40; ++i)
    est.push_back({static_cast<std::int64_t>(i) * 25000000 + 2500000,
                   {0.05 * i + 0.005, 0, 0},
                   Eigen::Quaterniond::Identity()});
  const Association a = associate(est, gt);
  ASSERT_EQ(a.est.size(), 40u);
  for (std::size_t i = 0; i < a.gt.size(); ++i) EXPECT_NEAR(a.gt[i].p.x(), a.est[i].p.x(), 1e-12);
  AssociationOptions nearest;
  nearest.interpolate = false;
  nearest.max_dt_s = 0.001;
  EXPECT_EQ(associate(est, gt, nearest).est.size(), 0u);
  nearest.max_dt_s = 0.003;
  EXPECT_EQ(associate(est, gt, nearest).est.size(), 40u);
  AssociationOptions tight;
  tight.max_gap_s = 0.004;
  tight.max_dt_s = 0.001;
  EXPECT_EQ(associate(est, gt, tight).est.size(), 0u);
}

TEST(EvalTrajectoryIo, TumAndEurocRoundTripExactly) {
  test::ScratchDir dir("tum");
  synth::Rng rng(4);
  Trajectory t = curvy(50);
  for (Pose& p : t) p.q = random_rotation(rng);
  write_tum(dir.path() / "a.tum", t);
  const Trajectory back = read_trajectory(dir.path() / "a.tum");
  ASSERT_EQ(back.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(back[i].t_ns, t[i].t_ns);
    EXPECT_EQ(back[i].p, t[i].p);
    EXPECT_LT(back[i].q.angularDistance(t[i].q), 1e-15);
  }
  test::write_file(dir.path() / "gt.csv",
                   "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], "
                   "q_RS_y [], q_RS_z []\r\n"
                   "1403636579763555584,1,2,3,1,0,0,0,0,0,0,0,0,0,0,0,0\r\n"
                   "1403636579768555584,1.5,2,3,0,1,0,0,0,0,0,0,0,0,0,0,0\r\n");
  const Trajectory e = read_trajectory(dir.path() / "gt.csv");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[1].t_ns, 1403636579768555584);
  EXPECT_EQ(e[1].p.x(), 1.5);
  EXPECT_EQ(e[1].q.x(), 1.0);
  EXPECT_EQ(parse_seconds_ns("1403636579.7635555845", "f", 1), 1403636579763555585);
  EXPECT_EQ(format_seconds(1403636579000000001), "1403636579.000000001");
  EXPECT_EQ(parse_seconds_ns("9223372035.999999999", "f", 1), 9223372035999999999LL);
  // Found by navion_fuzz_csv: whole seconds whose nanosecond count overflows int64.
  EXPECT_THROW(parse_seconds_ns("9403636579.773555584", "f", 7), dataset::DatasetError);
  EXPECT_THROW(parse_seconds_ns("9223372036", "f", 7), dataset::DatasetError);
  test::write_file(dir.path() / "bad.tum",
                   "# t x y z qx qy qz qw\n1.0 0 0 0 0 0 0 1\n2.0 0 0 0 0 0 1\n");
  try {
    read_trajectory(dir.path() / "bad.tum");
    ADD_FAILURE() << "short TUM row accepted";
  } catch (const dataset::DatasetError& err) {
    EXPECT_EQ(err.line(), 3u) << err.what();
  }
}

TEST(EvalPlot, DrawsBothPanels) {
  const Trajectory gt = curvy();
  Trajectory est = gt;
  for (std::size_t i = 0; i < est.size(); ++i)
    est[i].p.x() += 0.1 * std::sin(0.05 * static_cast<double>(i));
  const Metrics m = evaluate(est, gt);
  const cv::Mat img = plot_metrics(m, gt);
  ASSERT_EQ(img.type(), CV_8UC3);
  // Ground-truth green and estimate red pixels are present in the top view.
  int green = 0, red = 0;
  for (int y = 80; y < 720; ++y)
    for (int x = 90; x < 730; ++x) {
      const cv::Vec3b& p = img.at<cv::Vec3b>(y, x);
      green += p[1] > 120 && p[0] < 80 && p[2] < 80;
      red += p[2] > 180 && p[0] < 90 && p[1] < 90;
    }
  EXPECT_GT(green, 500);
  EXPECT_GT(red, 500);
}

std::string eval_error(const Trajectory& est, const Trajectory& gt, const EvalOptions& opt = {}) {
  try {
    evaluate(est, gt, opt);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool has_warning(const Metrics& m, const std::string& name) {
  for (const std::string& w : m.warnings)
    if (w.rfind(name + ":", 0) == 0) return true;
  return false;
}

// A stationary ground truth has no path: the normalized and relative errors
// are undefined (NaN, null in JSON) with a named warning, never 0 %.
TEST(EvalDegenerate, StationaryGroundTruthIsWarnedNeverZeroPercent) {
  Trajectory gt = curvy(200);
  for (Pose& p : gt) p.p = Eigen::Vector3d(1, 2, 3);
  Trajectory est = gt;
  synth::Rng rng(3);
  for (Pose& p : est) p.p += 0.5 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
  const Metrics m = evaluate(est, gt);
  EXPECT_GT(m.ate_rmse_m, 0.3);
  EXPECT_TRUE(std::isnan(m.normalized_error_pct)) << m.normalized_error_pct;
  EXPECT_TRUE(std::isnan(m.rpe_trans_mean_pct)) << m.rpe_trans_mean_pct;
  EXPECT_TRUE(has_warning(m, "stationary_ground_truth"));
  const nlohmann::json j = nlohmann::json::parse(to_json(m).dump());  // as written
  EXPECT_TRUE(j.at("normalized_error_pct").is_null()) << j.at("normalized_error_pct");
  EXPECT_TRUE(j.at("rpe_trans_mean_pct").is_null());
  ASSERT_FALSE(j.at("warnings").empty());
  EXPECT_NE(j.at("warnings")[0].get<std::string>().find("stationary_ground_truth"),
            std::string::npos);
}

TEST(EvalDegenerate, TooFewPosesNoOverlapAndDivergenceAreRefusedByName) {
  const Trajectory gt = curvy(100);
  EXPECT_NE(
      eval_error(gt, Trajectory(gt.begin(), gt.begin() + 1)).find("too_few_ground_truth_poses"),
      std::string::npos);
  EXPECT_NE(eval_error(gt, Trajectory{}).find("too_few_ground_truth_poses"), std::string::npos);
  // Two ground-truth rows 5 s apart: nothing to interpolate between.
  Trajectory two = {gt.front(), gt.back()};
  EXPECT_NE(eval_error(gt, two).find("no_overlap"), std::string::npos) << eval_error(gt, two);
  // The estimate after the ground truth ends.
  Trajectory later = gt;
  for (Pose& p : later) p.t_ns += 100'000'000'000;
  const std::string no = eval_error(later, gt);
  EXPECT_NE(no.find("no_overlap: only 0 of 100"), std::string::npos) << no;
  // A diverged estimate (x 1e300: squared errors overflow) and a NaN pose.
  Trajectory far = gt;
  for (Pose& p : far) p.p *= 1e300;
  const std::string div = eval_error(far, gt, {Alignment::kNone, {}, {0.1}});
  EXPECT_NE(div.find("estimate_diverged"), std::string::npos) << div;
  Trajectory bad = gt;
  bad[7].p.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(eval_error(bad, gt).find("not_finite: estimate pose 7"), std::string::npos);
}

TEST(EvalDegenerate, ShortOverlapIsWarned) {
  const Trajectory est = curvy(400);                          // 20 s
  const Trajectory gt(est.begin() + 100, est.begin() + 116);  // 0.75 s of it
  const Metrics m = evaluate(est, gt);
  EXPECT_EQ(m.matched, 16u);
  EXPECT_TRUE(has_warning(m, "short_overlap")) << (m.warnings.empty() ? "" : m.warnings[0]);
  EXPECT_FALSE(has_warning(evaluate(est, est), "short_overlap"));
}

TEST(EvalDegenerate, AssociationLimitsOutsideTheirRangeAreRefused) {
  const Trajectory gt = curvy(50);
  for (const double v : {1e10, std::numeric_limits<double>::infinity(), -1.0,
                         std::numeric_limits<double>::quiet_NaN()}) {
    EvalOptions o;
    o.association.interpolate = false;
    o.association.max_dt_s = v;
    EXPECT_NE(eval_error(gt, gt, o).find("max_dt_s"), std::string::npos) << v;
    o.association.max_dt_s = 0.02;
    o.association.max_gap_s = v;
    EXPECT_NE(eval_error(gt, gt, o).find("max_gap_s"), std::string::npos) << v;
  }
}

// Coordinates near 1e16 (one ulp is 2 m, more than the grid step) and
// non-finite or far-away estimates draw in bounded time: the grid has at
// most a fixed number of lines and pixel positions are clamped.
TEST(EvalPlot, FarAwayAndNonFiniteCoordinatesDrawInBoundedTime) {
  for (const double offset : {1e15, 1e16, 1e300}) {
    Trajectory gt = curvy(40);
    Metrics m = evaluate(gt, gt);
    for (Pose& p : gt) p.p.x() += offset;
    for (Pose& p : m.aligned_est) p.p.x() += offset;
    m.aligned_est[3].p.y() = std::numeric_limits<double>::infinity();
    m.aligned_est[4].p.x() = std::numeric_limits<double>::quiet_NaN();
    auto done = std::async(std::launch::async, [&] { return plot_metrics(m, gt); });
    if (done.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
      ADD_FAILURE() << "plot_metrics with coordinates offset by " << offset
                    << " m did not finish within 20 s";
      std::quick_exit(1);  // the drawing thread cannot be joined
    }
    const cv::Mat img = done.get();
    EXPECT_EQ(img.cols, 1500) << "offset " << offset;
  }
}

}  // namespace
}  // namespace navion::eval

namespace navion::eval {
namespace {

// The unaligned figures: an estimate equal to the ground truth in another
// frame (a rigid transform) has no drift once put on its first pose; one
// that drifts 1 cm per pose along x ends sum-of-drift away, exactly.
TEST(EvalUnaligned, DriftFromTheFirstPoseIsExact) {
  const Trajectory gt = curvy();
  synth::Rng rng(5);
  const Eigen::Quaterniond q = random_rotation(rng);
  const Trajectory moved = transformed(gt, q, Eigen::Vector3d(3, -2, 1), 1.0);
  const Metrics a = evaluate(moved, gt);
  EXPECT_LT(a.drift_final_m, 1e-9);
  EXPECT_LT(a.first_pose_rmse_m, 1e-9);
  EXPECT_LT(a.first_pose_rot_rmse_deg, 1e-6);
  Trajectory drifting = gt;
  for (std::size_t i = 0; i < drifting.size(); ++i)
    drifting[i].p.x() += 0.01 * static_cast<double>(i);
  const Metrics d = evaluate(drifting, gt);
  const double last = 0.01 * static_cast<double>(gt.size() - 1);
  EXPECT_NEAR(d.drift_final_m, last, 1e-9);
  EXPECT_NEAR(d.drift_pct, 100.0 * last / d.path_length_m, 1e-9);
  // RMSE of 0.01 i over i = 0 .. n-1: 0.01 sqrt((n-1)(2n-1)/6).
  const double n = static_cast<double>(gt.size());
  EXPECT_NEAR(d.first_pose_rmse_m, 0.01 * std::sqrt((n - 1) * (2 * n - 1) / 6), 1e-9);
  const nlohmann::json j = to_json(d);
  EXPECT_DOUBLE_EQ(j.at("drift_final_m").get<double>(), d.drift_final_m);
  EXPECT_TRUE(j.contains("first_pose_rot_rmse_deg"));
}

// Sim(3): the scale is reported and a scale off 1 by more than 10 % warned.
TEST(EvalUnaligned, Sim3ScaleIsReportedAndWarnedFarFromOne) {
  const Trajectory gt = curvy();
  EvalOptions o;
  o.alignment = Alignment::kSim3;
  const Metrics near = evaluate(
      transformed(gt, Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), 1.0 / 1.05), gt, o);
  EXPECT_NEAR(near.transform.s, 1.05, 1e-9);
  EXPECT_FALSE(has_warning(near, "scale_far_from_one"));
  const Metrics collapsed = evaluate(
      transformed(gt, Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), 200.0), gt, o);
  EXPECT_NEAR(collapsed.transform.s, 0.005, 1e-12);
  EXPECT_LT(collapsed.ate_rmse_m, 1e-9);  // what the free scale hides
  EXPECT_TRUE(has_warning(collapsed, "scale_far_from_one"));
  EXPECT_GT(collapsed.drift_pct, 1000.0);  // ... and the unaligned drift shows
  EXPECT_DOUBLE_EQ(to_json(collapsed).at("scale").get<double>(), collapsed.transform.s);
}

// The alignment's rotation needs a path spread over two axes (one
// horizontal for position + yaw): a straight or tiny path is warned; the
// curvy one is not.
TEST(EvalUnaligned, StraightOrTinyPathWarnsThatRotationIsUnobservable) {
  const Trajectory gt = curvy();
  EXPECT_FALSE(has_warning(evaluate(gt, gt), "rotation_unobservable"));
  Trajectory line = gt, tiny = gt, vertical = gt;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    line[i].p = Eigen::Vector3d(0.02 * static_cast<double>(i), 0, 1);
    tiny[i].p = 0.01 * gt[i].p;  // a 17 mm-like hover
    vertical[i].p = Eigen::Vector3d(0.3 * std::sin(0.05 * static_cast<double>(i)), 0,
                                    0.02 * static_cast<double>(i));
  }
  const Metrics ml = evaluate(line, line);
  EXPECT_TRUE(has_warning(ml, "rotation_unobservable"));
  EXPECT_LT(ml.spread_m[1], 1e-9);
  EXPECT_GT(ml.spread_m[0], 1.0);
  EXPECT_TRUE(has_warning(evaluate(tiny, tiny), "rotation_unobservable"));
  // A planar path in x-z: enough for SE(3), but position + yaw sees only x.
  EXPECT_FALSE(has_warning(evaluate(vertical, vertical), "rotation_unobservable"));
  EvalOptions yaw;
  yaw.alignment = Alignment::kPosYaw;
  const Metrics mv = evaluate(vertical, vertical, yaw);
  EXPECT_FALSE(has_warning(mv, "rotation_unobservable")) << mv.horizontal_spread_m;
  Trajectory up = gt;
  for (std::size_t i = 0; i < gt.size(); ++i)
    up[i].p = Eigen::Vector3d(0, 0, 0.02 * static_cast<double>(i));
  EXPECT_TRUE(has_warning(evaluate(up, up, yaw), "rotation_unobservable"));
}

// The top view is fitted to the estimate's span: an estimate over the first
// 5 % of a long flight still covers much of the panel; no ground truth gives
// a plot of the estimate alone.
TEST(EvalPlot, TopViewFitsAShortEstimateAndPlotsAnEstimateAlone) {
  const Trajectory gt = curvy(2000);
  const Trajectory est(gt.begin(), gt.begin() + 100);
  const cv::Mat img = plot_metrics(evaluate(est, gt), gt);
  int xmin = 10000, xmax = -1, ymin = 10000, ymax = -1;
  for (int y = 80; y < 720; ++y)
    for (int x = 90; x < 730; ++x) {
      const cv::Vec3b& p = img.at<cv::Vec3b>(y, x);
      if (p[2] > 180 && p[0] < 90 && p[1] < 90)
        xmin = std::min(xmin, x), xmax = std::max(xmax, x), ymin = std::min(ymin, y),
        ymax = std::max(ymax, y);
    }
  ASSERT_GE(xmax, 0) << "no estimate pixel in the top view";
  EXPECT_GT(std::max(xmax - xmin, ymax - ymin), 320) << "the estimate spans under half the panel";
  // Nothing drawn outside the panel's box beside the text and axes' labels:
  // the clipped ground truth stays inside.
  int outside = 0;
  for (int y = 730; y < 820; ++y)
    for (int x = 0; x < 850; ++x) {
      const cv::Vec3b& p = img.at<cv::Vec3b>(y, x);
      outside += p[1] > 120 && p[0] < 80 && p[2] < 80;
    }
  EXPECT_EQ(outside, 0);
  const cv::Mat alone = plot_estimate(est);
  int red = 0;
  for (int y = 80; y < 720; ++y)
    for (int x = 90; x < 730; ++x) {
      const cv::Vec3b& p = alone.at<cv::Vec3b>(y, x);
      red += p[2] > 180 && p[0] < 90 && p[1] < 90;
    }
  EXPECT_GT(red, 500);
}

}  // namespace
}  // namespace navion::eval
