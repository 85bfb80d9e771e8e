// The hostile-input probe suite: generated command lines of the `navion`
// program, each with its expected outcome, run as child processes with a
// time limit and classified.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace navion::probe {

// What one case expects of the run.
struct Case {
  Case(std::string family_, std::string name_, std::vector<std::string> args_, int exit_code_,
       std::string expect_)
      : family(std::move(family_)),
        name(std::move(name_)),
        args(std::move(args_)),
        exit_code(exit_code_),
        expect(std::move(expect_)) {}
  std::string family;             // "config", "eval", "dataset", "cli", "run"
  std::string name;               // what is hostile about the input
  std::vector<std::string> args;  // navion's arguments
  int exit_code = 1;              // expected exit status (0 accepted, 1 refused, 2 / 105 usage)
  std::string expect;             // substring the output must hold ("" = any)
  std::size_t max_output = 2000;  // the output (stdout + stderr) stays below this many bytes
  // Checked after the run (files written, run.json, metrics.json); returns
  // "" or what is wrong. Only called when the exit status matched.
  std::function<std::string()> check;
};

// How one run turned out. kOk is the expected outcome; the others, in the
// order they are checked, are failures.
enum class Outcome {
  kOk,
  kCrash,         // killed by a signal
  kHang,          // still running at the time limit (then killed)
  kSanitizer,     // an AddressSanitizer / UBSan report in the output
  kWrongExit,     // another exit status
  kWrongMessage,  // the expected text is missing
  kLongOutput,    // more output than the case allows
  kWroteLie,      // "wrote" for a file that is not there, or a bad file
};
const char* to_string(Outcome o);
constexpr int kOutcomes = 8;

struct Result {
  Outcome outcome = Outcome::kOk;
  int exit_code = 0;
  double seconds = 0;
  std::string output;  // first 64 KiB
  std::string detail;
};

// Runs `program args` with stdin from /dev/null, killing it after
// `timeout_s`.
Result run(const std::string& program, const Case& c, double timeout_s);

// The cases, with their input files under `dir` (which must exist).
std::vector<Case> config_key_cases(const std::filesystem::path& dir);   // one per key
std::vector<Case> config_file_cases(const std::filesystem::path& dir);  // structure, numbers
std::vector<Case> eval_cases(const std::filesystem::path& dir);
std::vector<Case> dataset_cases(const std::filesystem::path& dir);
std::vector<Case> cli_cases(const std::filesystem::path& dir);

}  // namespace navion::probe
