// The QoR report of the kernels a build has generated: reads every
// <n>.qor.json that rtl_gen wrote (scheduled latency, loops, registers,
// operators, memories, critical path, compile time), merges its scheduler
// "pipelines" into its "loops", adds the co-simulation figures
// of <n>.measured.json (NAVION_QOR_DIR, written by the rtl:: wrappers) and
// the gate count of gates.sh (Yosys onto osu018, cached in <n>.gates.json
// and keyed by the hash of the Verilog), writes the merged <n>.qor.json back
// and prints a table (text or Markdown) and/or a JSON array. With --profile,
// also the cycles per loop of <n>.profile.json (models built with PROFILE).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace navion::qor {

using Json = nlohmann::ordered_json;

struct Options {
  std::vector<std::string> roots;         // build trees (or single .qor.json files) to scan
  std::vector<std::string> kernels;       // module names or shell patterns; empty: all
  std::vector<std::string> measuredDirs;  // where <n>.measured.json is looked for (first hit wins)
  bool gates = false;                     // run Yosys where no up-to-date gate count is cached
  bool resynth = false;                   // run Yosys even where a cached count is up to date
  double timeoutS = 300;                  // per kernel
  std::string gatesScript;                // gates.sh
  std::string liberty;                    // "" : gates.sh's default (osu018)
  bool flatGates = false;  // flat synthesis of the whole kernel instead of hierarchical counting
  std::string gatesCache;  // gate counts of library modules, shared by the kernels ("": none)
  bool detail = false;     // loops, operators and memories per kernel
  bool profile = false;    // cycles per loop from <n>.profile.json
  int profileTop = 0;      // > 0: only the loops with the most cycles
};

// Cycles of a co-simulation profile per loop of the report.
struct LoopCycles {
  size_t loop = 0;         // index in the report's "loops"
  uint64_t inclusive = 0;  // in the loop's states and in those of its inner loops
  uint64_t self = 0;       // in the loop's own states
};
struct ProfileSummary {
  uint64_t calls = 0;
  uint64_t cycles = 0;            // all profiled cycles (the sum of the state visits)
  uint64_t outside = 0;           // in states outside any loop
  std::vector<LoopCycles> loops;  // in the order of the report's "loops"
};

// Every <n>.qor.json under the roots (a root may also be one file), sorted by
// module name; kernels not matching Options::kernels are left out.
std::vector<std::filesystem::path> findReports(const Options& options);

// The hash of a kernel's Verilog: its .v and every file of its .f list.
std::string verilogHash(const std::filesystem::path& qorJson);

// Runs gates.sh on the kernel of `qorJson` (its .f file list, top = module name).
// Returns the script's JSON ({"status": "ok"|"timeout"|"failed", ...}).
Json runGates(const std::filesystem::path& qorJson, const std::string& module,
              const Options& options);

// Reads one report and merges loops, measurements and (cached or new) gates into
// it; writes the merged report back to `qorJson`. Throws std::runtime_error
// naming the file for a missing or malformed report.
Json loadReport(const std::filesystem::path& qorJson, const Options& options, std::ostream& log);

// Adds the "state_visits" of `profile` (a <n>.profile.json; its "file" and
// the report's path in "report" name them in errors) per loop, by the
// report's "state_loops". Throws std::runtime_error naming both files when
// their state counts differ (the kernel was recompiled after the run).
ProfileSummary summarizeProfile(const Json& report, const Json& profile);

// The profile table of each report with a "profile": loops in report order
// (indented by depth), location, II, pipelined, inclusive cycles, % of the
// kernel's profiled cycles, own cycles, and the cycles outside any loop.
// `top` > 0: only the `top` loops with the most inclusive cycles.
void printProfile(const Json& report, const ProfileSummary& summary, std::ostream& out,
                  bool markdown, int top);

// Human tables.
void printTable(const std::vector<Json>& reports, std::ostream& out, bool markdown, bool detail);

// The whole command: scan, merge, print; returns the exit status.
int run(const Options& options, const std::string& markdownFile, const std::string& jsonFile,
        std::ostream& out, std::ostream& err);

}  // namespace navion::qor
