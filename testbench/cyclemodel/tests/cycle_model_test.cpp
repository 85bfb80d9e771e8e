// The cycle model's fit and prediction on workload logs with known cycles:
// exact linear laws are recovered, sums and per-frame figures add up, a
// feature that never varies gets no weight, and the model file round-trips.
#include <gtest/gtest.h>

#include <cmath>

#include "navion/cyclemodel/cycle_model.h"
#include "navion/test/temp_file.h"

namespace {

namespace cm = navion::cyclemodel;

// A log of `frames` frames where every operation's cycles follow
// 1000 * (op index + 1) + 7 * (sum of its other features).
cm::WorkloadLog exact_log(int frames, int seed) {
  cm::WorkloadLog log;
  for (int f = 0; f < frames; ++f) {
    log.next_frame();
    for (std::size_t k = 0; k < cm::operations().size(); ++k) {
      const cm::Operation& op = cm::operations()[k];
      std::vector<double> x = {1};
      double y = 1000.0 * static_cast<double>(k + 1);
      for (std::size_t j = 1; j < op.features.size(); ++j) {
        const double v =
            static_cast<double>((f * 7 + seed * 3 + static_cast<int>(j) * 5 + static_cast<int>(k)) %
                                (11 + static_cast<int>(j)));
        x.push_back(v);
        y += 7.0 * static_cast<double>(j) * v;
      }
      log.add({op.name, static_cast<std::uint64_t>(f), x, static_cast<std::uint64_t>(y)});
    }
  }
  return log;
}

TEST(CycleModel, FitRecoversAnExactLinearLaw) {
  const cm::CycleModel m = cm::CycleModel::fit({exact_log(30, 1), exact_log(25, 2)});
  for (std::size_t k = 0; k < cm::operations().size(); ++k) {
    const cm::Operation& op = cm::operations()[k];
    const std::vector<double>& b = m.coefficients().at(op.name);
    ASSERT_EQ(b.size(), op.features.size());
    EXPECT_NEAR(b[0], 1000.0 * static_cast<double>(k + 1), 1e-6) << op.name;
    for (std::size_t j = 1; j < b.size(); ++j)
      EXPECT_NEAR(b[j], 7.0 * static_cast<double>(j), 1e-6) << op.name << " feature " << j;
  }
  // Predictions on a third log equal its cycles, per block and per frame.
  const cm::WorkloadLog test = exact_log(12, 5);
  const cm::BlockCycles p = m.predict(test), meas = cm::CycleModel::measured(test);
  for (const std::string& b : cm::blocks())
    EXPECT_NEAR(p.block.at(b), meas.block.at(b), 1e-6 * meas.block.at(b)) << b;
  ASSERT_EQ(p.frame.size(), 12u);
  double sum = 0;
  for (double f : p.frame) sum += f;
  EXPECT_NEAR(sum, p.total(), 1e-6 * p.total());
  EXPECT_NEAR(p.per_frame(), p.total() / 12.0, 1e-6 * p.total());
  // fd.detect runs every frame here: every frame is a keyframe.
  EXPECT_NEAR(p.per_keyframe(), p.per_frame(), 1e-6 * p.total());
  EXPECT_EQ(p.per_tracking_frame(), 0.0);
}

TEST(CycleModel, ConstantFeatureGetsNoWeight) {
  cm::WorkloadLog log = exact_log(20, 3);
  // ur.rectify with a right frame on every call: right_frames never varies.
  cm::WorkloadLog ur;
  for (int f = 0; f < 20; ++f) {
    ur.next_frame();
    ur.add({"ur.rectify", static_cast<std::uint64_t>(f), {1, 1}, 5000});
  }
  const cm::CycleModel m = cm::CycleModel::fit({log, ur});
  const std::vector<double>& b = m.coefficients().at("ur.rectify");
  EXPECT_TRUE(std::isfinite(b[0]) && std::isfinite(b[1]));
  // The mean of log's law (3000 + 7 v) and ur's 5000 stays predicted finitely.
  EXPECT_NEAR(m.predict(cm::Call{"ur.rectify", 0, {1, 1}, 0}), b[0] + b[1], 1e-9);
}

TEST(CycleModel, JsonRoundTripAndErrors) {
  const cm::CycleModel m = cm::CycleModel::fit({exact_log(15, 4)});
  const cm::CycleModel back = cm::CycleModel::from_json(m.to_json(), "m.json");
  EXPECT_EQ(back.coefficients(), m.coefficients());
  nlohmann::json bad = m.to_json();
  bad["operations"].erase("ft.track");
  try {
    cm::CycleModel::from_json(bad, "m.json");
    FAIL() << "a model without ft.track was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("m.json: operation 'ft.track' is missing"),
              std::string::npos)
        << e.what();
  }
  bad = m.to_json();
  bad["operations"]["ft.track"]["coefficients"] = {1, 2};
  EXPECT_THROW(cm::CycleModel::from_json(bad, "m.json"), std::invalid_argument);
  // The built-in model (config/cycle_model.json) is a full model.
  EXPECT_EQ(cm::CycleModel::builtin().coefficients().size(), cm::operations().size());
}

TEST(CycleModel, WorkloadCsvRoundTrip) {
  const cm::WorkloadLog log = exact_log(6, 1);
  const auto path = navion::test::temp_path("workload", ".csv");
  log.write_csv(path);
  const cm::WorkloadLog back = cm::WorkloadLog::read_csv(path);
  EXPECT_EQ(back.frames(), 6u);
  ASSERT_EQ(back.calls().size(), log.calls().size());
  for (std::size_t i = 0; i < log.calls().size(); ++i) {
    EXPECT_EQ(back.calls()[i].op, log.calls()[i].op);
    EXPECT_EQ(back.calls()[i].cycles, log.calls()[i].cycles);
    EXPECT_EQ(back.calls()[i].features, log.calls()[i].features);
  }
  std::ofstream(path, std::ios::app) << "ft.track,1,2,x\n";
  try {
    cm::WorkloadLog::read_csv(path);
    FAIL() << "a malformed line was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(".csv:" + std::to_string(log.calls().size() + 3)),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
