// Command-line options of the QoR report, shared by `rtl_gen_qor` and `navion qor`.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "qor_tool.h"

namespace navion::qor {

struct CommandLine {
  Options options;
  std::string markdown;
  std::string json;
};

// Adds the options to `app`; the defaults come from the build that compiled the tool.
inline std::shared_ptr<CommandLine> addOptions(CLI::App& app) {
  auto c = std::make_shared<CommandLine>();
  c->options.gatesScript = NAVION_QOR_GATES_SCRIPT;
  app.add_option(
         "roots", c->options.roots,
         "Build trees (or single <kernel>.qor.json files) to scan; default: the build of this tool")
      ->default_str(NAVION_QOR_BUILD_DIR);
  app.add_option("-k,--kernel", c->options.kernels,
                 "Kernel (module) name or shell pattern; repeatable; default: all");
  app.add_flag("-g,--gates", c->options.gates,
               "Run Yosys where no up-to-date gate count is cached");
  app.add_flag("--resynth", c->options.resynth,
               "Run Yosys again even where a cached gate count is up to date");
  app.add_option("-t,--timeout", c->options.timeoutS, "Yosys time limit per kernel, seconds")
      ->default_val(300);
  app.add_flag(
      "--flat", c->options.flatGates,
      "Synthesize each kernel flat (default: count hierarchically, each library module and "
      "parameter set synthesized once, see gates.sh --hier)");
  app.add_option(
      "--gates-cache", c->options.gatesCache,
      "Directory of the library modules' gate counts (default: <first root>/qor/gate_modules)");
  app.add_option("--liberty", c->options.liberty,
                 "Liberty file (default: qflow-tech-osu018 osu018_stdcells.lib)");
  app.add_option("--measured", c->options.measuredDirs,
                 "Directory of <kernel>.measured.json (default: $NAVION_QOR_DIR, then <root>/qor)");
  app.add_flag("-d,--detail", c->options.detail, "Loops, operators and memories of every kernel");
  app.add_flag("--profile", c->options.profile,
               "Cycles per loop from <kernel>.profile.json (models built with PROFILE), looked "
               "for where <kernel>.measured.json is");
  app.add_option("--profile-top", c->options.profileTop,
                 "With --profile: only the N loops with the most cycles (implies --profile)");
  app.add_option("--markdown", c->markdown,
                 "Also write the table (with details when -d) as Markdown to FILE");
  app.add_option("--json", c->json, "Also write the merged reports as one JSON array to FILE");
  app.add_option("--gates-script", c->options.gatesScript, "The gate-count script")
      ->default_str(NAVION_QOR_GATES_SCRIPT);
  return c;
}

// Fills in the defaults that depend on the environment; call before run().
inline void finishOptions(CommandLine& c) {
  if (c.options.roots.empty()) c.options.roots.push_back(NAVION_QOR_BUILD_DIR);
  if (c.options.profileTop > 0) c.options.profile = true;
  if (c.options.gatesCache.empty() && std::filesystem::is_directory(c.options.roots.front()))
    c.options.gatesCache = c.options.roots.front() + "/qor/gate_modules";
  if (c.options.measuredDirs.empty()) {
    if (const char* d = std::getenv("NAVION_QOR_DIR"); d && *d) c.options.measuredDirs.push_back(d);
    for (const std::string& r : c.options.roots) c.options.measuredDirs.push_back(r + "/qor");
  }
}

}  // namespace navion::qor
