// navion: the project's command-line program (one subcommand per *_command.cpp).
#include <iostream>
#include <map>

#include "command.h"

int main(int argc, char** argv) {
  navion::cli::set_command_line(argc, argv);
  CLI::App app{"Navion HLS: datasets, generator, evaluation and pipeline runs"};
  app.require_subcommand(1);
  std::map<const CLI::App*, std::pair<std::string, navion::cli::Action>> actions;
  for (const navion::cli::Command& c : navion::cli::commands()) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    actions[sub] = {c.name, c.setup(*sub)};
  }
  // CLI11 says "A subcommand is required" for an unknown one; name it and list them.
  std::string list;
  bool known = false;
  for (const navion::cli::Command& c : navion::cli::commands()) {
    list += (list.empty() ? "" : ", ") + c.name;
    known |= argc > 1 && c.name == argv[1];
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::string name = argv[1];
    if (name.size() > 40) name = name.substr(0, 32) + "...";
    std::cerr << "navion: unknown subcommand '" << name << "' (subcommands: " << list
              << "; navion --help)\n";
    return 2;
  }
  CLI11_PARSE(app, argc, argv);
  for (const CLI::App* sub : app.get_subcommands()) {
    auto it = actions.find(sub);
    if (it == actions.end()) continue;
    try {
      return it->second.second();
    } catch (const std::exception& e) {
      std::cerr << "navion " << it->second.first << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  return 1;
}
