// libFuzzer target: evaluation of an estimate against ground truth (TUM or
// EuRoC CSV text for each, split at the first line "==="), with options taken
// from the first byte. Each trajectory parses or is refused with a
// DatasetError; evaluate() gives a finite ATE or refuses with
// std::invalid_argument; the JSON serializes and the plot draws (in bounded
// time: libFuzzer's -timeout catches a hang).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "navion/dataset/error.h"
#include "navion/eval/metrics.h"
#include "navion/eval/plot.h"
#include "navion/eval/trajectory.h"

namespace {

navion::Trajectory parse(const std::string& text, const char* name) {
  return text.find(',') != std::string::npos ? navion::eval::parse_euroc_csv(text, name)
                                             : navion::eval::parse_tum(text, name);
}

[[noreturn]] void fail(const char* why) {
  std::fprintf(stderr, "eval_fuzz: %s\n", why);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t flags = data[0];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  const std::size_t split = text.find("\n===\n");
  if (split == std::string::npos) return 0;
  navion::Trajectory est, gt;
  try {
    est = parse(text.substr(0, split + 1), "est.tum");
    gt = parse(text.substr(split + 5), "gt.tum");
  } catch (const navion::dataset::DatasetError&) {
    return 0;
  }
  navion::eval::EvalOptions opt;
  opt.alignment = static_cast<navion::eval::Alignment>(flags % 4);
  opt.association.interpolate = (flags & 4) == 0;
  if (flags & 8) opt.association.max_dt_s = 0.5;
  if (flags & 16) opt.association.max_gap_s = 10.0;
  navion::eval::Metrics m;
  try {
    m = navion::eval::evaluate(est, gt, opt);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  if (!std::isfinite(m.ate_rmse_m)) fail("finite ATE expected from an accepted evaluation");
  if (m.normalized_error_pct == 0 && m.ate_rmse_m > 1e-300)
    fail("0 % normalized error for an error");
  if (std::isnan(m.normalized_error_pct) && m.warnings.empty())
    fail("undefined normalized error without a warning");
  (void)navion::eval::to_json(m).dump();
  (void)navion::eval::plot_metrics(m, gt);
  return 0;
}
