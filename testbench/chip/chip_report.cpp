#include "navion/chip/chip_report.h"

#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "navion/chip/chip_cycles.h"

namespace navion::chip {

namespace {

constexpr double kPaperCyclesPerFrame = 880e3;
constexpr double kPaperFps = 71.0;
constexpr double kPaperKfRatio = 3.8;  // keyframe over non-keyframe cycles
constexpr double kPaperBeKeyframesPerS = 32.0;
constexpr double kPaperVfeKB = 439.4, kPaperBeKB = 412.6, kPaperTotalKB = 854.0;

const nlohmann::json& need(const nlohmann::json& j, const char* key, const char* what) {
  if (!j.is_object() || !j.contains(key))
    throw std::invalid_argument(std::string(what) + " has no \"" + key + "\"");
  return j.at(key);
}

// The block a memory of the top belongs to, from its name (g_vfe_*, ...).
std::string block_of(const std::string& name) {
  for (const char* p : {"g_vfe", "g_vprm"})
    if (name.rfind(p, 0) == 0) return "vfe";
  for (const char* p : {"g_ife", "g_iprm"})
    if (name.rfind(p, 0) == 0) return "ife";
  for (const char* p : {"g_be", "g_bcfg", "g_feat"})
    if (name.rfind(p, 0) == 0) return "be";
  return "other";
}

}  // namespace

nlohmann::json chip_report(const nlohmann::json& metrics, const nlohmann::json& qor) {
  const nlohmann::json& cyc =
      need(metrics, "chip_cycles", "the run's metrics.json (not --chip rtl)");
  const nlohmann::json& nkf = need(cyc, "non_keyframe", "chip_cycles");
  const nlohmann::json& kf = need(cyc, "keyframe", "chip_cycles");
  const nlohmann::json& bkf = need(cyc, "be_keyframe", "chip_cycles");
  const double nkf_mean = need(nkf, "mean", "chip_cycles.non_keyframe").get<double>();
  const double kf_mean = need(kf, "mean", "chip_cycles.keyframe").get<double>();
  const double n_nkf = need(nkf, "count", "chip_cycles.non_keyframe").get<double>();
  const double n_kf = need(kf, "count", "chip_cycles.keyframe").get<double>();
  const double frames = n_nkf + n_kf;
  const double mean_all = frames > 0 ? (nkf_mean * n_nkf + kf_mean * n_kf) / frames : 0.0;

  std::map<std::string, double> by_block, by_kind;
  for (const nlohmann::json& m : need(qor, "memories", "the QoR")) {
    const std::string kind = m.value("kind", "");
    if (kind == "port") continue;
    const double bits = m.value("bits", 0.0);
    by_block[block_of(m.value("name", ""))] += bits;
    by_kind[kind] += bits;
  }
  nlohmann::json mem_blocks = nlohmann::json::object(), mem_kinds = nlohmann::json::object();
  double total_bits = 0;
  for (const auto& [b, bits] : by_block) {
    mem_blocks[b] = {{"bits", bits}, {"kB", bits / 8e3}};
    total_bits += bits;
  }
  for (const auto& [k, bits] : by_kind) mem_kinds[k] = {{"bits", bits}, {"kB", bits / 8e3}};

  nlohmann::json r;
  r["frames"] = frames;
  r["cycles"] = {{"non_keyframe", nkf},
                 {"keyframe", kf},
                 {"be_keyframe", bkf},
                 {"mean_per_frame", mean_all},
                 {"keyframe_over_non_keyframe", nkf_mean > 0 ? kf_mean / nkf_mean : 0.0}};
  r["rates"] = {{"fps_at_62_5MHz", mean_all > 0 ? kFrameClockHz / mean_all : 0.0},
                {"non_keyframe_fps_at_62_5MHz", nkf_mean > 0 ? kFrameClockHz / nkf_mean : 0.0},
                {"be_keyframes_per_s_at_83_3MHz",
                 bkf.value("mean", 0.0) > 0 ? kBackEndClockHz / bkf.value("mean", 0.0) : 0.0}};
  r["memory"] = {{"by_block", mem_blocks},
                 {"by_kind", mem_kinds},
                 {"total_bits", total_bits},
                 {"total_kB", total_bits / 8e3}};
  r["register_bits"] = need(qor, "register_bits", "the QoR");
  r["states"] = need(qor, "states", "the QoR");
  r["critical_path_ns"] = need(qor, "critical_path_ns", "the QoR");
  r["clock_ns"] = need(qor, "clock_ns", "the QoR");
  r["paper"] = {
      {"cycles_per_frame", kPaperCyclesPerFrame},
      {"fps_at_62_5MHz", kPaperFps},
      {"keyframe_over_non_keyframe", kPaperKfRatio},
      {"be_keyframes_per_s_at_83_3MHz", kPaperBeKeyframesPerS},
      {"memory_kB", {{"vfe", kPaperVfeKB}, {"be", kPaperBeKB}, {"total", kPaperTotalKB}}}};
  // Busy fractions per block (the RTL's per-sub-module counters).
  r["busy"] = cyc.contains("busy") ? cyc["busy"] : nlohmann::json::object();
  if (r["busy"].empty())
    r["not_measured"] = {"busy fraction per block (a run without the RTL's busy counters)"};
  return r;
}

std::string chip_report_markdown(const nlohmann::json& r) {
  std::ostringstream os;
  char buf[256];
  auto row = [&](const char* what, const std::string& ours, const std::string& paper) {
    os << "| " << what << " | " << ours << " | " << paper << " |\n";
  };
  auto num = [&](double v, const char* fmt) {
    std::snprintf(buf, sizeof buf, fmt, v);
    return std::string(buf);
  };
  const nlohmann::json& c = r.at("cycles");
  const nlohmann::json& p = r.at("paper");
  os << "| figure | measured in navion_chip_top (RTL) | paper |\n|---|---|---|\n";
  row("frames", num(r.at("frames").get<double>(), "%.0f"), "");
  row("cycles per non-keyframe (mean / p95 / max)",
      num(c["non_keyframe"]["mean"].get<double>(), "%.0f") + " / " +
          num(c["non_keyframe"]["p95"].get<double>(), "%.0f") + " / " +
          num(c["non_keyframe"]["max"].get<double>(), "%.0f"),
      "");
  row("cycles per keyframe (mean / p95 / max)",
      num(c["keyframe"]["mean"].get<double>(), "%.0f") + " / " +
          num(c["keyframe"]["p95"].get<double>(), "%.0f") + " / " +
          num(c["keyframe"]["max"].get<double>(), "%.0f"),
      "");
  row("cycles per frame, mean", num(c["mean_per_frame"].get<double>(), "%.0f"),
      num(p["cycles_per_frame"].get<double>(), "~%.0f"));
  row("keyframe / non-keyframe cycles", num(c["keyframe_over_non_keyframe"].get<double>(), "%.2f"),
      num(p["keyframe_over_non_keyframe"].get<double>(), "%.1f"));
  row("frames/s at 62.5 MHz", num(r["rates"]["fps_at_62_5MHz"].get<double>(), "%.1f"),
      num(p["fps_at_62_5MHz"].get<double>(), "%.0f"));
  row("back-end keyframes (whole frame call) per s at 83.3 MHz",
      num(r["rates"]["be_keyframes_per_s_at_83_3MHz"].get<double>(), "%.1f"),
      num(p["be_keyframes_per_s_at_83_3MHz"].get<double>(), "%.0f"));
  const nlohmann::json& m = r.at("memory");
  const nlohmann::json& pm = p.at("memory_kB");
  for (const char* b : {"vfe", "ife", "be", "other"})
    if (m["by_block"].contains(b))
      row((std::string("memory, ") + b + " [kB]").c_str(),
          num(m["by_block"][b]["kB"].get<double>(), "%.1f"),
          pm.contains(b) ? num(pm[b].get<double>(), "%.1f") : "");
  row("memory, total [kB]", num(m["total_kB"].get<double>(), "%.1f"),
      num(pm["total"].get<double>(), "%.0f"));
  row("register bits", num(r["register_bits"].get<double>(), "%.0f"), "");
  row("FSM states", num(r["states"].get<double>(), "%.0f"), "");
  row("rtl_gen critical path [ns]", num(r["critical_path_ns"].get<double>(), "%.2f"),
      "clock " + num(r["clock_ns"].get<double>(), "%.0f") + " ns here");
  if (r.contains("busy") && !r["busy"].empty()) {
    // The blocks in sequence or in parallel: the share of each kind of call's
    // cycles each block was busy.
    os << "\n| block | busy, non-keyframes | busy, keyframes | busy, back-end keyframes |\n"
          "|---|---|---|---|\n";
    for (const auto& [block, f] : r["busy"].items())
      os << "| " << block << " | " << num(100 * f.value("non_keyframe", 0.0), "%.1f") << " % | "
         << num(100 * f.value("keyframe", 0.0), "%.1f") << " % | "
         << num(100 * f.value("be_keyframe", 0.0), "%.1f") << " % |\n";
  }
  return os.str();
}

}  // namespace navion::chip
