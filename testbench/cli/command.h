// Registration point of the `navion` program's subcommands. Each subcommand lives in
// its own <name>_command.cpp and registers itself:
//
//   NAVION_REGISTER_COMMAND(synth, "synth", "Generate a synthetic sequence", setup_synth)
//
// where setup_synth(CLI::App& sub) adds the options to `sub` and returns the action
// (an int-returning function, the exit status) run when the subcommand is chosen.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace navion::cli {

using Action = std::function<int()>;

struct Command {
  std::string name;
  std::string description;
  std::function<Action(CLI::App&)> setup;
};

bool register_command(Command command);
const std::vector<Command>& commands();

// Option checks with short messages ("--duration: -1 is outside [0.05, 86400] s"):
// a finite number in [lo, hi], and a plain decimal integer in [0, max] (no
// sign, no exponent: "-1" would wrap to 2^64 - 1, "1e23" truncate).
CLI::Validator number_in(double lo, double hi, const std::string& unit);
CLI::Validator unsigned_integer(std::uint64_t max);

// The program's argv, as main received it (run.json records it).
void set_command_line(int argc, char** argv);
const std::vector<std::string>& command_line();

}  // namespace navion::cli

#define NAVION_REGISTER_COMMAND(ident, name, description, setup) \
  static const bool navion_cli_command_##ident =                 \
      ::navion::cli::register_command({name, description, setup})
