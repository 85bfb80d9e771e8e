// The QoR report of the kernels a build has generated: reads every
// <n>.qor.json that rtl_gen wrote (scheduled latency, loops, registers,
// operators, memories, critical path, compile time), adds the "loops" of
// <n>.stats.json when the scheduler reports them, the co-simulation figures
// of <n>.measured.json (NAVION_QOR_DIR, written by the rtl:: wrappers) and
// the gate count of gates.sh (Yosys onto osu018, cached in <n>.gates.json
// and keyed by the hash of the Verilog), writes the merged <n>.qor.json back
// and prints a table (text or Markdown) and/or a JSON array.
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
  bool flatGates = false;                 // flat synthesis of the whole kernel instead of hierarchical counting
  std::string gatesCache;                 // gate counts of library modules, shared by the kernels ("": none)
  bool detail = false;                    // loops, operators and memories per kernel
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

// Human tables.
void printTable(const std::vector<Json>& reports, std::ostream& out, bool markdown, bool detail);

// The whole command: scan, merge, print; returns the exit status.
int run(const Options& options, const std::string& markdownFile, const std::string& jsonFile,
        std::ostream& out, std::ostream& err);

}  // namespace navion::qor
