#include "navion/sweep/adapt.h"

#include "navion/golden/common/yaml_params.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace navion::sweep {

namespace {

Point point_of(const std::vector<SearchParameter>& search, const std::vector<std::size_t>& at,
               const std::string& base) {
  std::vector<std::pair<std::string, std::string>> kv;
  for (std::size_t i = 0; i < search.size(); ++i)
    kv.emplace_back(search[i].key, search[i].values[at[i]]);
  return point_from_assignments(kv, base, "navion adapt");
}

// The sequences of the seeds, and for a folder the gv.seed of each.
struct Seeds {
  std::vector<DatasetSpec> datasets;
  std::vector<std::string> gv_seeds;  // folder: one per seed; synthetic: empty
};

Seeds make_seeds(const DatasetSpec& d, int n) {
  Seeds s;
  if (d.synthetic) {
    for (int i = 0; i < n; ++i) s.datasets.push_back(with_seed(d, d.seed + i));
  } else {
    s.datasets.push_back(d);
    for (int i = 0; i < n; ++i) s.gv_seeds.push_back(std::to_string(12345 + i));
  }
  return s;
}

// Evaluates the points on every seed (one sweep) and judges them.
std::vector<Evaluation> evaluate(const std::vector<Point>& points, Seeds& seeds,
                                 const AdaptOptions& a, const SweepOptions& o, const Backend& b) {
  Grid g;
  g.file = "navion adapt";
  for (const Point& p : points)
    for (const Override& ov : p.overrides)
      if (std::find(g.keys.begin(), g.keys.end(), ov.key) == g.keys.end()) g.keys.push_back(ov.key);
  // A folder: every point once per gv.seed.
  const std::size_t per = seeds.gv_seeds.empty() ? 1 : seeds.gv_seeds.size();
  for (const Point& p : points) {
    if (seeds.gv_seeds.empty()) {
      g.points.push_back(p);
      continue;
    }
    for (const std::string& s : seeds.gv_seeds) {
      Point q = p;
      q.overrides.push_back({"gv.seed", s, YAML::Node(s)});
      g.points.push_back(q);
    }
  }
  if (!seeds.gv_seeds.empty()) g.keys.push_back("gv.seed");
  const SweepReport r = run_sweep(g, seeds.datasets, o, b);
  if (r.interrupted) throw std::runtime_error("interrupted; run the same command again to resume");
  std::vector<Evaluation> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    Evaluation e;
    e.point = points[i];
    for (std::size_t d = 0; d < seeds.datasets.size(); ++d)
      for (std::size_t k = 0; k < per; ++k) {
        const RunRow& row = r.rows[d * g.points.size() + i * per + k];
        e.errors.push_back(row.status == "complete" ? row.normalized_error_pct : NAN);
        e.cycles.push_back(row.cycles_per_frame);
      }
    bool ok = !e.errors.empty();
    double sum = 0, worst = 0, cost = 0;
    for (std::size_t k = 0; k < e.errors.size(); ++k) {
      ok = ok && std::isfinite(e.errors[k]) && std::isfinite(e.cycles[k]);
      sum += e.errors[k];
      worst = std::max(worst, e.errors[k]);
      cost += e.cycles[k];
    }
    if (ok) {
      e.error = a.worst ? worst : sum / static_cast<double>(e.errors.size());
      e.cost = cost / static_cast<double>(e.cycles.size());
      e.meets = e.error <= a.target_error_pct;
    }
    out.push_back(e);
  }
  return out;
}

}  // namespace

std::vector<SearchParameter> default_search() {
  return {
      {"keyframe.max_features", {"200", "150", "120", "100", "80", "60", "40"}},
      {"ft.max_iterations", {"30", "20", "15", "10"}},
      {"keyframe.interval", {"0.2", "0.3", "0.4"}},
      {"keyframe.min_tracked", {"50", "35", "20"}},
  };
}

SearchParameter parse_search(const std::string& s, const std::string& base_config) {
  const auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
    throw std::invalid_argument("--search '" + s +
                                "': expected key=v1,v2,... (most expensive first)");
  SearchParameter p;
  p.key = s.substr(0, eq);
  std::stringstream ss(s.substr(eq + 1));
  std::string v;
  while (std::getline(ss, v, ',')) {
    if (v.empty()) throw std::invalid_argument("--search '" + s + "': an empty value");
    point_from_assignments({{p.key, v}}, base_config, "--search " + p.key);
    p.values.push_back(v);
  }
  return p;
}

nlohmann::json Evaluation::to_json() const {
  nlohmann::json j;
  for (const Override& o : point.overrides) j["parameters"][o.key] = o.value;
  const auto num = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  };
  j["errors_pct"] = nlohmann::json::array();
  for (double e : errors) j["errors_pct"].push_back(num(e));
  j["cycles_per_frame"] = nlohmann::json::array();
  for (double c : cycles) j["cycles_per_frame"].push_back(num(c));
  j["error_pct"] = num(error);
  j["cost_cycles_per_frame"] = num(cost);
  j["meets_target"] = meets;
  return j;
}

double AdaptResult::saving_pct() const {
  return std::isfinite(maximum.cost) && maximum.cost > 0
             ? 100.0 * (1.0 - chosen.cost / maximum.cost)
             : NAN;
}

nlohmann::json AdaptResult::to_json(const AdaptOptions& o, const DatasetSpec& d) const {
  nlohmann::json j;
  j["dataset"] = d.spec;
  j["target_error_pct"] = o.target_error_pct;
  j["judged_on"] = o.worst ? "worst" : "mean";
  j["seeds"] = o.seeds;
  j["objective"] = "cycles";
  j["search"] = "greedy coordinate descent from the maximum configuration";
  for (const SearchParameter& p : o.search) j["space"][p.key] = p.values;
  j["feasible"] = feasible;
  j["maximum"] = maximum.to_json();
  j["chosen"] = chosen.to_json();
  const double s = saving_pct();
  j["saving_pct"] = std::isfinite(s) ? nlohmann::json(s) : nlohmann::json(nullptr);
  j["tried"] = nlohmann::json::array();
  for (const Evaluation& e : tried) j["tried"].push_back(e.to_json());
  return j;
}

AdaptResult adapt(const DatasetSpec& dataset, const AdaptOptions& a, const SweepOptions& o,
                  const Backend& backend) {
  if (a.search.empty()) throw std::invalid_argument("navion adapt: nothing to search");
  Seeds seeds = make_seeds(dataset, a.seeds);
  std::vector<std::size_t> at(a.search.size(), 0);
  std::vector<bool> frozen(a.search.size(), false);
  AdaptResult res;
  res.maximum = evaluate({point_of(a.search, at, o.base_config)}, seeds, a, o, backend)[0];
  res.tried.push_back(res.maximum);
  res.chosen = res.maximum;
  res.feasible = res.maximum.meets;
  if (!res.feasible) return res;
  for (int round = 1;; ++round) {
    std::vector<std::size_t> which;
    std::vector<Point> moves;
    for (std::size_t i = 0; i < a.search.size(); ++i) {
      if (frozen[i] || at[i] + 1 >= a.search[i].values.size()) continue;
      std::vector<std::size_t> next = at;
      ++next[i];
      // A move the cross-field rules refuse (keyframe.min_tracked above
      // keyframe.max_features) waits until another parameter allows it.
      try {
        moves.push_back(point_of(a.search, next, o.base_config));
      } catch (const golden::ParamError& e) {
        std::cerr << "navion adapt: skipping " << a.search[i].key << "="
                  << a.search[i].values[next[i]] << " this round: " << e.what() << "\n";
        continue;
      }
      which.push_back(i);
    }
    if (moves.empty()) break;
    std::cerr << "navion adapt: round " << round << ", " << moves.size() << " moves from "
              << res.chosen.point.label() << "\n";
    const std::vector<Evaluation> ev = evaluate(moves, seeds, a, o, backend);
    std::size_t best = ev.size();
    for (std::size_t k = 0; k < ev.size(); ++k) {
      res.tried.push_back(ev[k]);
      if (!ev[k].meets) {
        frozen[which[k]] = true;
        continue;
      }
      // Only a cheaper configuration is a step.
      if (ev[k].cost >= res.chosen.cost) continue;
      if (best == ev.size() || ev[k].cost < ev[best].cost) best = k;
    }
    if (best == ev.size()) break;
    ++at[which[best]];
    res.chosen = ev[best];
  }
  return res;
}

}  // namespace navion::sweep
