#include "navion/cyclemodel/cycle_model.h"

#include <Eigen/Dense>
#include <numeric>
#include <stdexcept>

namespace navion::cyclemodel {

namespace {

BlockCycles accumulate(const WorkloadLog& log, const auto& cycles_of) {
  BlockCycles b;
  const std::size_t frames = static_cast<std::size_t>(log.frames());
  b.frame.assign(frames, 0.0);
  b.keyframe.assign(frames, false);
  for (const std::string& blk : blocks()) b.block[blk] = 0.0;
  for (const Call& c : log.calls()) {
    const double y = cycles_of(c);
    b.block[operation(c.op).block] += y;
    if (c.frame < frames) {
      b.frame[c.frame] += y;
      if (c.op == "fd.detect") b.keyframe[c.frame] = true;
    }
  }
  return b;
}

}  // namespace

double BlockCycles::total() const {
  double t = 0;
  for (const auto& [k, v] : block) t += v;
  return t;
}

double BlockCycles::per_frame() const { return frame.empty() ? 0.0 : total() / frame.size(); }

double BlockCycles::per_keyframe() const {
  double s = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < frame.size(); ++i)
    if (keyframe[i]) s += frame[i], ++n;
  return n ? s / n : 0.0;
}

double BlockCycles::per_tracking_frame() const {
  double s = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < frame.size(); ++i)
    if (!keyframe[i]) s += frame[i], ++n;
  return n ? s / n : 0.0;
}

CycleModel CycleModel::fit(const std::vector<WorkloadLog>& logs) {
  CycleModel m;
  std::size_t frames = 0;
  for (const WorkloadLog& l : logs) frames += l.frames();
  for (const Operation& op : operations()) {
    std::vector<const Call*> rows;
    for (const WorkloadLog& l : logs)
      for (const Call& c : l.calls())
        if (c.op == op.name) rows.push_back(&c);
    if (rows.empty())
      throw std::invalid_argument(std::string("cycle model: no call of ") + op.name +
                                  " in the calibration runs (RTL runs of every VFE stage, "
                                  "stereo, are needed)");
    const Eigen::Index n = static_cast<Eigen::Index>(rows.size());
    const Eigen::Index k = static_cast<Eigen::Index>(op.features.size());
    Eigen::MatrixXd X(n, k);
    Eigen::VectorXd y(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < k; ++j) X(i, j) = rows[i]->features[j];
      y(i) = static_cast<double>(rows[i]->cycles);
    }
    // Column-pivoting QR: a feature that never varies (collinear with the
    // constant) gets a zero coefficient instead of an ill-posed one.
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
    qr.setThreshold(1e-9);
    const Eigen::VectorXd b = qr.solve(y);
    m.coef_[op.name] = std::vector<double>(b.data(), b.data() + b.size());
    m.calibration["calls"][op.name] = rows.size();
  }
  m.calibration["frames"] = frames;
  return m;
}

CycleModel CycleModel::from_json(const nlohmann::json& j, const std::string& source) {
  CycleModel m;
  if (!j.is_object() || !j.contains("operations") || !j["operations"].is_object())
    throw std::invalid_argument(source + ": expected an object with \"operations\"");
  for (const Operation& op : operations()) {
    const auto it = j["operations"].find(op.name);
    if (it == j["operations"].end())
      throw std::invalid_argument(source + ": operation '" + op.name + "' is missing");
    const nlohmann::json& o = *it;
    if (!o.contains("features") || o["features"].size() != op.features.size())
      throw std::invalid_argument(source + ": operation '" + op.name + "' must list " +
                                  std::to_string(op.features.size()) + " features");
    for (std::size_t i = 0; i < op.features.size(); ++i)
      if (o["features"][i] != op.features[i])
        throw std::invalid_argument(source + ": operation '" + op.name + "' feature " +
                                    std::to_string(i) + " must be '" + op.features[i] + "'");
    if (!o.contains("coefficients") || !o["coefficients"].is_array() ||
        o["coefficients"].size() != op.features.size())
      throw std::invalid_argument(source + ": operation '" + op.name + "' needs " +
                                  std::to_string(op.features.size()) + " coefficients");
    std::vector<double> c;
    for (const auto& v : o["coefficients"]) {
      if (!v.is_number())
        throw std::invalid_argument(source + ": operation '" + op.name +
                                    "': a coefficient is not a number");
      c.push_back(v.get<double>());
    }
    m.coef_[op.name] = c;
  }
  for (const auto& [name, v] : j["operations"].items()) operation(name);  // unknown: an error
  if (j.contains("calibration")) m.calibration = j["calibration"];
  return m;
}

nlohmann::json CycleModel::to_json() const {
  nlohmann::json j;
  for (const Operation& op : operations()) {
    nlohmann::json o;
    o["block"] = op.block;
    o["features"] = op.features;
    o["coefficients"] = coef_.at(op.name);
    j["operations"][op.name] = o;
  }
  j["calibration"] = calibration;
  return j;
}

double CycleModel::predict(const Call& c) const {
  const std::vector<double>& b = coef_.at(c.op);
  return std::inner_product(b.begin(), b.end(), c.features.begin(), 0.0);
}

BlockCycles CycleModel::predict(const WorkloadLog& log) const {
  return accumulate(log, [this](const Call& c) { return predict(c); });
}

BlockCycles CycleModel::measured(const WorkloadLog& log) {
  return accumulate(log, [](const Call& c) { return static_cast<double>(c.cycles); });
}

nlohmann::json prediction_json(const BlockCycles& p) {
  nlohmann::json j;
  const double frames = p.frame.empty() ? 1.0 : static_cast<double>(p.frame.size());
  for (const auto& [b, v] : p.block) j["blocks"][b] = {{"cycles", v}, {"per_frame", v / frames}};
  j["total"] = p.total();
  j["per_frame"] = p.per_frame();
  j["per_keyframe"] = p.per_keyframe();
  j["per_tracking_frame"] = p.per_tracking_frame();
  j["frames"] = p.frame.size();
  std::size_t kf = 0;
  for (bool k : p.keyframe) kf += k;
  j["keyframes"] = kf;
  return j;
}

}  // namespace navion::cyclemodel
