#include "qor_tool.h"

#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace navion::qor {

namespace fs = std::filesystem;

namespace {

const std::string kSuffix = ".qor.json";

std::string moduleOf(const fs::path& p) {
  std::string n = p.filename().string();
  return n.size() > kSuffix.size() ? n.substr(0, n.size() - kSuffix.size()) : n;
}

// <dir>/<module> for <dir>/<module>.qor.json
fs::path stemOf(const fs::path& qorJson) { return qorJson.parent_path() / moduleOf(qorJson); }

fs::path withSuffix(const fs::path& qorJson, const std::string& suffix) {
  return fs::path(stemOf(qorJson).string() + suffix);
}

bool selected(const std::string& module, const Options& o) {
  if (o.kernels.empty()) return true;
  for (const std::string& k : o.kernels)
    if (k == module || fnmatch(k.c_str(), module.c_str(), 0) == 0) return true;
  return false;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return "";
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Json parseFile(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error(p.string() + ": cannot read");
  try {
    return Json::parse(in);
  } catch (const Json::parse_error& e) {
    throw std::runtime_error(p.string() + ": not valid JSON: " + e.what());
  }
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// 1,234,567
std::string grouped(uint64_t v) {
  std::string s = std::to_string(v), out;
  int n = 0;
  for (auto it = s.rbegin(); it != s.rend(); ++it) {
    if (n && n % 3 == 0) out += ',';
    out += *it;
    ++n;
  }
  return {out.rbegin(), out.rend()};
}

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

uint64_t u64(const Json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return 0;
  return j[key].get<uint64_t>();
}

// "dir/file.cpp:12" -> "file.cpp:12"
std::string baseLocation(const std::string& loc) {
  size_t colon = loc.find_last_of(':');
  size_t slash = loc.find_last_of('/', colon == std::string::npos ? std::string::npos : colon);
  return slash == std::string::npos ? loc : loc.substr(slash + 1);
}

// Copies what the scheduler says about a loop (the report's "pipelines":
// name, location, ii_requested, ii_achieved, pipelined, res_mii, rec_mii,
// depth = pipeline stages, trip_count, reason) onto its "loops", matched by
// name, else by file:line.
void mergeScheduledLoops(Json& report) {
  if (!report.contains("pipelines") || !report["pipelines"].is_array()) return;
  const Json pipelines = report["pipelines"];
  Json& loops = report["loops"];
  for (const Json& s : pipelines) {
    if (!s.is_object()) continue;
    std::string name = s.value("name", s.value("label", std::string()));
    std::string location = baseLocation(s.value("location", std::string()));
    Json* target = nullptr;
    for (Json& l : loops)
      if (!name.empty() && l.value("name", "") == name) target = &l;
    for (Json& l : loops)
      if (!target && !location.empty() && baseLocation(l.value("location", "")) == location)
        target = &l;
    if (!target) {
      loops.push_back({{"name", name}, {"location", location}});
      target = &loops.back();
    }
    const bool pipelined = s.contains("pipelined")
                               ? s.value("pipelined", false)
                               : s.value("ii_requested", 0) > 0 && s.value("ii_achieved", 0) > 0;
    for (const char* key : {"ii_requested", "res_mii", "rec_mii", "reason"})
      if (s.contains(key)) (*target)[key] = s[key];
    if (s.contains("depth")) (*target)["pipeline_depth"] = s["depth"];
    if (s.contains("trip_count") && s["trip_count"].is_number() &&
        !(target->contains("trip_count") && (*target)["trip_count"].is_number()))
      (*target)["trip_count"] = s["trip_count"];
    (*target)["pipelined"] = pipelined;
    if (pipelined || !target->contains("ii_achieved")) {
      if (s.contains("ii_achieved")) (*target)["ii_achieved"] = s["ii_achieved"];
    }
    if (pipelined && target->contains("trip_count") && (*target)["trip_count"].is_number() &&
        s.contains("ii_achieved") && s["ii_achieved"].is_number()) {
      // (trip - 1) x II + the stages of one iteration
      const uint64_t trip = (*target)["trip_count"].get<uint64_t>(),
                     ii = s["ii_achieved"].get<uint64_t>();
      const uint64_t stages =
          s.contains("depth") && s["depth"].is_number() ? s["depth"].get<uint64_t>() : ii;
      if (trip > 0) (*target)["cycles"] = (trip - 1) * ii + stages;
    }
    (*target)["ii_source"] = "scheduler";
  }
}

std::string gatesCell(const Json& g) {
  if (g.is_null()) return "-";
  std::string st = g.value("status", "");
  if (st == "ok") return grouped(uint64_t(std::llround(g.value("nand2_eq", 0.0))));
  if (st == "timeout") return "timeout (" + fixed(g.value("timeout_s", 0.0), 0) + " s)";
  return st.empty() ? "?" : st;
}

std::string measuredCell(const Json& m) {
  if (!m.is_object()) return "-";
  uint64_t lo = u64(m, "cycles_min"), hi = u64(m, "cycles_max");
  if (lo == hi) return grouped(lo);
  return grouped(lo) + "-" + grouped(hi);
}

std::string loopsCell(const Json& loops, size_t limit) {
  std::string s;
  size_t n = 0;
  for (const Json& l : loops) {
    if (n == limit) {
      s += " +" + std::to_string(loops.size() - n);
      break;
    }
    s += (n ? " " : "") + l.value("name", std::string("?")) + "=" +
         (l.contains("ii_achieved") && l["ii_achieved"].is_number()
              ? std::to_string(l["ii_achieved"].get<int>())
              : "?");
    if (l.value("pipelined", false)) s += "p";
    ++n;
  }
  return s.empty() ? "-" : s;
}

// A table as Markdown or as text in aligned columns; left[i]: column i is
// left-aligned (else right-aligned, as Markdown's "---:").
void printRows(std::ostream& out, bool markdown, const std::vector<std::string>& head,
               const std::vector<std::vector<std::string>>& rows, const std::vector<bool>& left) {
  if (markdown) {
    out << "|";
    for (const std::string& h : head) out << " " << h << " |";
    out << "\n|";
    for (size_t i = 0; i < head.size(); ++i) out << (left[i] ? "---|" : "---:|");
    out << "\n";
    for (const auto& row : rows) {
      out << "|";
      for (const std::string& c : row) out << " " << c << " |";
      out << "\n";
    }
    return;
  }
  std::vector<size_t> w(head.size());
  for (size_t i = 0; i < head.size(); ++i) {
    w[i] = head[i].size();
    for (const auto& row : rows) w[i] = std::max(w[i], row[i].size());
  }
  auto line = [&](const std::vector<std::string>& cells) {
    for (size_t i = 0; i < cells.size(); ++i)
      out << (i ? "  " : "") << (left[i] ? std::left : std::right) << std::setw(int(w[i]))
          << cells[i];
    out << std::right << "\n";
  };
  line(head);
  for (const auto& row : rows) line(row);
}

}  // namespace

std::vector<fs::path> findReports(const Options& o) {
  std::vector<fs::path> found;
  for (const std::string& root : o.roots) {
    fs::path r(root);
    std::error_code ec;
    if (fs::is_regular_file(r, ec)) {
      if (selected(moduleOf(r), o)) found.push_back(r);
      continue;
    }
    if (!fs::is_directory(r, ec)) throw std::runtime_error(root + ": no such file or directory");
    for (auto it =
             fs::recursive_directory_iterator(r, fs::directory_options::skip_permission_denied, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (ec) break;
      const fs::path& p = it->path();
      if (it->is_directory(ec)) {
        std::string n = p.filename().string();
        if (n == "obj" || n == "CMakeFiles" || n == ".git") it.disable_recursion_pending();
        continue;
      }
      std::string n = p.filename().string();
      if (n.size() > kSuffix.size() &&
          n.compare(n.size() - kSuffix.size(), kSuffix.size(), kSuffix) == 0 &&
          selected(moduleOf(p), o))
        found.push_back(p);
    }
  }
  std::sort(found.begin(), found.end(), [](const fs::path& a, const fs::path& b) {
    return std::make_pair(moduleOf(a), a.string()) < std::make_pair(moduleOf(b), b.string());
  });
  found.erase(std::unique(found.begin(), found.end()), found.end());
  return found;
}

std::string verilogHash(const fs::path& qorJson) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a
  auto feed = [&](const std::string& s) {
    for (unsigned char c : s) {
      h ^= c;
      h *= 1099511628211ull;
    }
  };
  const fs::path list = withSuffix(qorJson, ".f");
  std::istringstream files(readFile(list));
  feed(readFile(withSuffix(qorJson, ".v")));
  for (std::string f; std::getline(files, f);)
    if (!f.empty()) feed(f + "\n" + readFile(f));
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

Json runGates(const fs::path& qorJson, const std::string& module, const Options& o) {
  const fs::path list = withSuffix(qorJson, ".f");
  if (!fs::exists(list)) return Json{{"status", "failed"}, {"error", list.string() + " not found"}};
  std::string cmd = shellQuote(o.gatesScript) + " --top " + shellQuote(module) + " --timeout " +
                    fixed(o.timeoutS, 2) + " --filelist " + shellQuote(list.string());
  if (!o.liberty.empty()) cmd += " --liberty " + shellQuote(o.liberty);
  if (!o.flatGates) {
    cmd += " --hier";
    if (!o.gatesCache.empty()) cmd += " --cache " + shellQuote(o.gatesCache);
  }
  cmd += " 2>&1";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return Json{{"status", "failed"}, {"error", "cannot run " + o.gatesScript}};
  std::string text;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  int rc = ::pclose(p);
  Json j = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object() || !j.contains("status")) {
    return Json{{"status", "failed"},
                {"exit_code", rc},
                {"error", "gates.sh printed no result: " + text.substr(0, 400)}};
  }
  return j;
}

Json loadReport(const fs::path& qorJson, const Options& o, std::ostream& log) {
  Json report = parseFile(qorJson);
  const std::string module = moduleOf(qorJson);
  for (const char* key :
       {"kernel", "latency", "loops", "registers", "operators", "memories", "critical_path_ns"}) {
    if (!report.is_object() || !report.contains(key))
      throw std::runtime_error(qorJson.string() + ": field '" + key +
                               "' missing (not a report rtl_gen wrote?)");
  }
  if (!report["loops"].is_array() || !report["operators"].is_array() ||
      !report["memories"].is_array())
    throw std::runtime_error(qorJson.string() +
                             ": fields 'loops', 'operators' and 'memories' must be arrays");

  mergeScheduledLoops(report);

  std::vector<fs::path> dirs;
  for (const std::string& d : o.measuredDirs) dirs.emplace_back(d);
  dirs.push_back(qorJson.parent_path());
  report["measured"] = nullptr;
  for (const fs::path& d : dirs) {
    const fs::path m = d / (module + ".measured.json");
    if (!fs::exists(m)) continue;
    try {
      Json mj = parseFile(m);
      if (!mj.is_object() || !mj.contains("calls"))
        throw std::runtime_error(m.string() + ": field 'calls' missing");
      mj["file"] = m.string();
      report["measured"] = mj;
    } catch (const std::exception& e) {
      log << "qor: " << e.what() << "\n";
    }
    break;
  }

  const std::string hash = verilogHash(qorJson);
  const fs::path cache = withSuffix(qorJson, ".gates.json");
  Json cached = nullptr;
  bool stale = false;
  if (fs::exists(cache)) {
    Json c = Json::parse(readFile(cache), nullptr, false);
    // A count made with the other method (flat / hierarchical) is stale too.
    const std::string method = c.is_object() ? c.value("gate_method", "flat") : "";
    if (c.is_object() && c.value("verilog_hash", "") == hash &&
        method == (o.flatGates ? "flat" : "hierarchical"))
      cached = c;
    else
      stale = c.is_object();
  }
  // A cached time-out is tried again with a longer limit.
  const bool retry = cached.is_object() && cached.value("status", "") == "timeout" &&
                     cached.value("timeout_s", 0.0) < o.timeoutS;
  Json gates = cached.is_null() && stale ? Json{{"status", "stale"}} : cached;
  if (o.resynth || (o.gates && (cached.is_null() || retry))) {
    log << "qor: Yosys on " << module << " (limit " << fixed(o.timeoutS, 0) << " s) ... "
        << std::flush;
    gates = runGates(qorJson, module, o);
    gates["verilog_hash"] = hash;
    gates["gate_method"] =
        o.flatGates
            ? "flat"
            : "hierarchical";  // asked for (a single-file kernel is counted flat either way)
    log << gates.value("status", "?");
    if (gates.contains("seconds")) log << ", " << gates["seconds"] << " s";
    log << "\n";
    if (gates.value("status", "") != "failed") std::ofstream(cache) << gates.dump(2) << "\n";
  }
  report["gates"] = gates;
  std::ofstream(qorJson) << report.dump(2) << "\n";

  // The profile is looked for where the measurements are; it is not written
  // into the report on disk.
  if (o.profile) {
    for (const fs::path& d : dirs) {
      const fs::path p = d / (module + ".profile.json");
      if (!fs::exists(p)) continue;
      try {
        Json pj = parseFile(p);
        pj["file"] = p.string();
        pj["report"] = qorJson.string();
        report["profile"] = pj;
      } catch (const std::exception& e) {
        log << "qor: " << e.what() << "\n";
      }
      break;
    }
  }
  return report;
}

ProfileSummary summarizeProfile(const Json& report, const Json& profile) {
  const std::string module =
      report.contains("kernel") ? report["kernel"].value("module", std::string("?")) : "?";
  const std::string reportFile = profile.value("report", module + ".qor.json");
  const std::string profileFile = profile.value("file", module + ".profile.json");
  if (!report.contains("state_loops") || !report["state_loops"].is_array())
    throw std::runtime_error(reportFile +
                             ": field 'state_loops' missing (written by an rtl_gen without "
                             "profiles; build the kernel again)");
  if (!profile.is_object() || !profile.contains("state_visits") ||
      !profile["state_visits"].is_array())
    throw std::runtime_error(profileFile + ": field 'state_visits' missing");
  const Json& states = report["state_loops"];
  const Json& visits = profile["state_visits"];
  if (states.size() != visits.size())
    throw std::runtime_error(profileFile + " has " + std::to_string(visits.size()) +
                             " states but " + reportFile + " has " + std::to_string(states.size()) +
                             " (the kernel was compiled again after the profile was recorded; "
                             "delete the profile and run again)");
  const Json& loops = report["loops"];
  // Parents from the depths: the loops are listed in preorder.
  std::vector<int> parent(loops.size(), -1);
  std::vector<int> open;  // enclosing loops of the current one, outermost first
  for (size_t i = 0; i < loops.size(); ++i) {
    if (!loops[i].contains("depth") || !loops[i]["depth"].is_number()) continue;
    const int depth = loops[i]["depth"].get<int>();
    while (!open.empty() && loops[size_t(open.back())]["depth"].get<int>() >= depth)
      open.pop_back();
    if (!open.empty()) parent[i] = open.back();
    open.push_back(int(i));
  }
  ProfileSummary s;
  s.calls = u64(profile, "calls");
  std::vector<uint64_t> inclusive(loops.size()), self(loops.size());
  for (size_t k = 0; k < states.size(); ++k) {
    const uint64_t v = visits[k].is_number() ? visits[k].get<uint64_t>() : 0;
    const int l = states[k].is_number_integer() ? states[k].get<int>() : -1;
    s.cycles += v;
    if (l < 0) {
      s.outside += v;
      continue;
    }
    if (size_t(l) >= loops.size())
      throw std::runtime_error(reportFile + ": state " + std::to_string(k) + " names loop " +
                               std::to_string(l) + " of " + std::to_string(loops.size()));
    self[size_t(l)] += v;
    for (int a = l; a >= 0; a = parent[size_t(a)]) inclusive[size_t(a)] += v;
  }
  for (size_t i = 0; i < loops.size(); ++i)
    if (loops[i].contains("depth")) s.loops.push_back({i, inclusive[i], self[i]});
  return s;
}

void printProfile(const Json& report, const ProfileSummary& summary, std::ostream& out,
                  bool markdown, int top) {
  const Json& loops = report["loops"];
  const Json& profile = report.contains("profile") ? report["profile"] : Json::object();
  std::vector<LoopCycles> shown = summary.loops;
  if (top > 0 && shown.size() > size_t(top)) {
    std::vector<LoopCycles> byCycles = shown;
    std::stable_sort(
        byCycles.begin(), byCycles.end(),
        [](const LoopCycles& a, const LoopCycles& b) { return a.inclusive > b.inclusive; });
    byCycles.resize(size_t(top));
    std::sort(byCycles.begin(), byCycles.end(),
              [](const LoopCycles& a, const LoopCycles& b) { return a.loop < b.loop; });
    shown = byCycles;
  }
  auto percent = [&](uint64_t v) {
    return summary.cycles ? fixed(100.0 * double(v) / double(summary.cycles), 1) : std::string("-");
  };
  const std::vector<std::string> head = {"loop", "at", "II", "pipelined", "cycles", "%", "self"};
  std::vector<std::vector<std::string>> rows;
  for (const LoopCycles& c : shown) {
    const Json& l = loops[c.loop];
    std::string indent;  // two spaces per level (Markdown would drop them)
    for (int k = 1; k < l.value("depth", 1); ++k) indent += markdown ? "&nbsp;&nbsp;" : "  ";
    rows.push_back({indent + l.value("name", std::string("?")),
                    l.value("location", std::string("-")),
                    l.contains("ii_achieved") && l["ii_achieved"].is_number()
                        ? std::to_string(l["ii_achieved"].get<int>())
                        : "-",
                    l.value("pipelined", false) ? "yes" : "no", grouped(c.inclusive),
                    percent(c.inclusive), grouped(c.self)});
  }
  rows.push_back({"(outside loops)", "", "", "", grouped(summary.outside), percent(summary.outside),
                  grouped(summary.outside)});
  const std::string module = report["kernel"].value("module", "?");
  out << "\n"
      << (markdown ? "#### " : "== ") << module << " profile: " << grouped(summary.calls)
      << (summary.calls == 1 ? " call, " : " calls, ") << grouped(summary.cycles) << " cycles";
  if (top > 0 && shown.size() < summary.loops.size())
    out << ", top " << shown.size() << " of " << summary.loops.size() << " loops by cycles";
  out << " (" << profile.value("file", std::string("?")) << ")\n\n";
  printRows(out, markdown, head, rows, {true, true, false, true, false, false, false});
}

void printTable(const std::vector<Json>& reports, std::ostream& out, bool markdown, bool detail) {
  const std::vector<std::string> head = {
      "kernel",    "states",     "path states", "sched. cycles", "measured cycles",
      "Mcycles/s", "loops (II)", "reg bits",    "mem bits",      "ops",
      "crit. ns",  "NAND2 eq.",  "FFs",         "rtl_gen s"};
  std::vector<std::vector<std::string>> rows;
  for (const Json& r : reports) {
    const Json& lat = r["latency"];
    const Json& m = r["measured"];
    const Json& g = r["gates"];
    int ops = 0;
    for (const Json& op : r["operators"]) ops += op.value("count", 0);
    std::string sched = "data-dep.";
    if (lat.contains("scheduled_cycles") && lat["scheduled_cycles"].is_number()) {
      const uint64_t hi = lat["scheduled_cycles"].get<uint64_t>();
      sched = grouped(hi);
      if (lat.contains("scheduled_min_cycles") && lat["scheduled_min_cycles"].is_number() &&
          lat["scheduled_min_cycles"].get<uint64_t>() != hi)
        sched = grouped(lat["scheduled_min_cycles"].get<uint64_t>()) + "-" + sched;
    }
    std::string speed = m.is_object() && m.value("cycles_per_second", 0.0) > 0
                            ? fixed(m["cycles_per_second"].get<double>() / 1e6, 2)
                            : "-";
    std::string ffs =
        g.is_object() && g.value("status", "") == "ok" ? grouped(u64(g, "flip_flops")) : "-";
    rows.push_back({r["kernel"].value("module", "?"), std::to_string(lat.value("fsm_states", 0)),
                    std::to_string(lat.value("straight_path_states", 0)), sched, measuredCell(m),
                    speed, loopsCell(r["loops"], markdown ? 8 : 3),
                    grouped(u64(r["registers"], "bits")), grouped(u64(r, "memory_bits")),
                    std::to_string(ops), fixed(r.value("critical_path_ns", 0.0), 2), gatesCell(g),
                    ffs, fixed(r["kernel"].value("compile_seconds", 0.0), 2)});
  }
  std::vector<bool> left(head.size(), false);
  left[0] = left[6] = true;
  printRows(out, markdown, head, rows, left);
  if (!detail) return;
  for (const Json& r : reports) {
    const std::string module = r["kernel"].value("module", "?");
    out << "\n"
        << (markdown ? "#### " : "== ") << module << " (top " << r["kernel"].value("top", "?")
        << ", clock " << r["kernel"].value("clock_ns", 0.0) << " ns)\n\n";
    if (!r["loops"].empty()) {
      out << (markdown ? "| loop | at | depth | iteration states | trip count | II | pipelined | "
                         "cycles |\n"
                         "|---|---|---:|---:|---:|---:|---|---:|\n"
                       : "loops:\n");
      for (const Json& l : r["loops"]) {
        auto num = [&](const char* k) {
          return l.contains(k) && l[k].is_number() ? grouped(l[k].get<uint64_t>())
                                                   : std::string("-");
        };
        std::string pipe = l.value("pipelined", false)
                               ? "yes"
                               : "no (" + l.value("reason", std::string("-")) + ")";
        if (l.value("pipelined", false) && l.contains("ii_requested"))
          pipe =
              "yes, II " + num("ii_requested") + " asked" +
              (l.value("reason", std::string()).empty() ? ""
                                                        : ": " + l.value("reason", std::string()));
        std::vector<std::string> c = {
            std::string(size_t(std::max(0, l.value("depth", 1) - 1)) * 2, ' ') +
                l.value("name", std::string("?")),
            l.value("location", std::string("-")),
            num("depth"),
            num("iteration_states"),
            num("trip_count"),
            num("ii_achieved"),
            pipe,
            num("cycles")};
        if (markdown) {
          out << "|";
          for (const std::string& s : c) out << " " << s << " |";
          out << "\n";
        } else {
          out << "  " << c[0] << " (" << c[1] << "): " << c[3] << " states/iteration, trip " << c[4]
              << ", II " << c[5] << ", pipelined " << c[6] << ", cycles " << c[7] << "\n";
        }
      }
      out << "\n";
    }
    out << (markdown ? "Operators: " : "operators: ");
    bool first = true;
    for (const Json& op : r["operators"]) {
      out << (first ? "" : ", ") << op.value("kind", "?") << op.value("width", 0) << " x "
          << op.value("count", 0);
      first = false;
    }
    out << (first ? "none" : "") << "\n\n";
    bool any = false;
    for (const Json& mem : r["memories"]) {
      if (!any)
        out << (markdown ? "| memory | kind | words x width | bits |\n|---|---|---:|---:|\n"
                         : "memories:\n");
      any = true;
      std::string words = mem.contains("words") && mem["words"].is_number()
                              ? grouped(mem["words"].get<uint64_t>())
                              : "port";
      std::string shape = words + " x " + std::to_string(mem.value("width", 0));
      if (markdown)
        out << "| " << mem.value("name", "?") << " | " << mem.value("kind", "?") << " | " << shape
            << " | " << grouped(u64(mem, "bits")) << " |\n";
      else
        out << "  " << mem.value("name", "?") << " (" << mem.value("kind", "?") << "): " << shape
            << ", " << grouped(u64(mem, "bits")) << " bits\n";
    }
    if (any) out << "\n";
    const Json& g = r["gates"];
    if (g.is_object() && g.value("status", "") == "failed")
      out << "Yosys failed: " << g.value("error", std::string()) << "\n\n";
  }
}

int run(const Options& o, const std::string& markdownFile, const std::string& jsonFile,
        std::ostream& out, std::ostream& err) {
  std::vector<fs::path> files;
  try {
    files = findReports(o);
  } catch (const std::exception& e) {
    err << "qor: " << e.what() << "\n";
    return 2;
  }
  if (files.empty()) {
    err << "qor: no <kernel>.qor.json found under";
    for (const std::string& r : o.roots) err << " " << r;
    err << (o.kernels.empty() ? "" : " for the selected kernels") << " (build the kernels first)\n";
    return 1;
  }
  std::vector<Json> reports;
  int status = 0;
  for (const fs::path& f : files) {
    try {
      reports.push_back(loadReport(f, o, err));
    } catch (const std::exception& e) {
      err << "qor: " << e.what() << "\n";
      status = 1;
    }
  }
  std::vector<std::pair<const Json*, ProfileSummary>> profiles;
  if (o.profile) {
    for (const Json& r : reports) {
      if (!r.contains("profile")) continue;
      try {
        profiles.emplace_back(&r, summarizeProfile(r, r["profile"]));
      } catch (const std::exception& e) {
        err << "qor: " << e.what() << "\n";
        status = 1;
      }
    }
    if (profiles.empty() && status == 0)
      err << "qor: --profile: no <kernel>.profile.json for the selected kernels (build them with "
             "PROFILE or -DNAVION_RTL_PROFILE=ON and run them with NAVION_QOR_DIR set)\n";
  }
  printTable(reports, out, false, o.detail);
  for (const auto& [r, summary] : profiles) printProfile(*r, summary, out, false, o.profileTop);
  if (!markdownFile.empty()) {
    std::ofstream md(markdownFile);
    if (!md) {
      err << "qor: cannot write " << markdownFile << "\n";
      return 2;
    }
    printTable(reports, md, true, o.detail);
    for (const auto& [r, summary] : profiles) printProfile(*r, summary, md, true, o.profileTop);
  }
  if (!jsonFile.empty()) {
    std::ofstream js(jsonFile);
    if (!js) {
      err << "qor: cannot write " << jsonFile << "\n";
      return 2;
    }
    js << Json(reports).dump(2) << "\n";
  }
  return status;
}

}  // namespace navion::qor
