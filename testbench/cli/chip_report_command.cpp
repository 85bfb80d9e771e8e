// navion chip-report: the chip's figures measured in navion_chip_top's RTL
// (chip_report.h). Either from a finished `navion run --chip rtl` folder
// (--run DIR), or it runs one first (--dataset D, or the default synthetic
// sequence with --preset/--duration/--seed) into <out>.run/ with this same
// program. Writes --out (JSON) and, with --markdown, the table, atomically.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "command.h"
#include "navion/chip/chip_binding.h"
#include "navion/chip/chip_report.h"
#include "navion/common/atomic_file.h"

namespace {

namespace fs = std::filesystem;

struct Args {
  std::string run, dataset, out, markdown, config, preset = "easy", qor;
  double duration_s = 10.0;
  std::uint64_t seed = 1;
};

nlohmann::json read_json(const fs::path& p, const char* what) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error(std::string(what) + " " + p.string() + " cannot be read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(p.string() + ": not JSON (" + e.what() + ")");
  }
}

// `navion run --chip rtl ...` into dir, with this program; its exit status.
int run_chip_rtl(const Args& a, const fs::path& dir) {
  std::vector<std::string> argv = {fs::read_symlink("/proc/self/exe").string(),
                                   "run",
                                   "--chip",
                                   "rtl",
                                   "--out",
                                   dir.string(),
                                   "--force"};
  if (!a.dataset.empty()) {
    argv.insert(argv.end(), {"--dataset", a.dataset});
  } else {
    argv.insert(argv.end(), {"--preset", a.preset, "--duration", std::to_string(a.duration_s),
                             "--seed", std::to_string(a.seed)});
  }
  if (!a.config.empty()) argv.insert(argv.end(), {"--config", a.config});
  std::vector<char*> cargv;
  for (std::string& s : argv) cargv.push_back(s.data());
  cargv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start navion run");
  if (pid == 0) {
    ::execv(cargv[0], cargv.data());
    std::perror("navion chip-report: exec");
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

navion::cli::Action setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("--run", a->run, "A finished `navion run --chip rtl` folder to report on");
  app.add_option("--dataset", a->dataset,
                 "Run this EuRoC folder through the chip's RTL first (into <out>.run/)");
  app.add_option("--config", a->config, "Configuration for that run (navion run --config)");
  app.add_option("--preset", a->preset, "Without --run or --dataset: the synthetic preset")
      ->check(CLI::IsMember({"easy", "medium", "difficult"}))
      ->capture_default_str();
  app.add_option("--duration", a->duration_s, "... its length [s]")
      ->check(navion::cli::number_in(0.05, 86400.0, "s"))
      ->capture_default_str();
  app.add_option("--seed", a->seed, "... its seed")->capture_default_str();
  app.add_option("--qor", a->qor, "rtl_gen's QoR of navion_chip_top (default: this build's)");
  app.add_option("--out", a->out, "The report (JSON)")->required();
  app.add_option("--markdown", a->markdown, "The report as a Markdown table");
  return [a] {
    try {
      fs::path run = a->run;
      if (run.empty()) {
        if (!navion::chip::chip_rtl_binding()) {
          std::cerr << "navion chip-report: error: this navion was built without the chip's RTL "
                       "(-DNAVION_CHIP_RTL=ON); give --run with a folder of a `navion run --chip "
                       "rtl`\n";
          return 2;
        }
        run = a->out + ".run";
        if (const int st = run_chip_rtl(*a, run); st != 0) {
          std::cerr << "navion chip-report: error: navion run --chip rtl exited with " << st
                    << "\n";
          return 1;
        }
      }
      std::string qor = a->qor;
      if (qor.empty()) {
        const navion::chip::ChipBinding* b = navion::chip::chip_rtl_binding();
        if (!b) {
          std::cerr << "navion chip-report: error: give --qor (chip_top.qor.json): this build has "
                       "no chip RTL\n";
          return 2;
        }
        qor = b->qor_path;
      }
      const nlohmann::json report = navion::chip::chip_report(
          read_json(run / "metrics.json", "the run's metrics"), read_json(qor, "the QoR"));
      navion::write_file_atomic(a->out, report.dump(2) + "\n");
      std::printf("wrote %s\n", a->out.c_str());
      if (!a->markdown.empty()) {
        navion::write_file_atomic(a->markdown, navion::chip::chip_report_markdown(report));
        std::printf("wrote %s\n", a->markdown.c_str());
      }
      std::fputs(navion::chip::chip_report_markdown(report).c_str(), stdout);
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "navion chip-report: error: " << e.what() << "\n";
      return 1;
    }
  };
}

}  // namespace

NAVION_REGISTER_COMMAND(chip_report, "chip-report",
                        "The chip's figures measured in navion_chip_top's RTL (cycles, rates, "
                        "memory, registers) next to the paper's",
                        setup);
