// navion config: loads a configuration file (or the defaults) and prints every
// key with its value, or writes the configuration reference page
// (docs/config.md) made from the range table.
#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "navion/common/atomic_file.h"
#include "navion/chip/register_writes.h"
#include "navion/golden/vio/config.h"
#include "navion/golden/vio/config_reference.h"

namespace {

struct ConfigArgs {
  std::string config;
  std::string markdown;
};

navion::cli::Action setup(CLI::App& app) {
  auto a = std::make_shared<ConfigArgs>();
  app.add_option("--config", a->config,
                 "Configuration file to check and print (default: the defaults)")
      ->check(CLI::ExistingFile);
  app.add_option("--markdown", a->markdown,
                 "Write the configuration reference page (docs/config.md) to this file");
  return [a] {
    if (!a->markdown.empty()) {
      navion::write_file_atomic(a->markdown, navion::golden::vio::config_reference_markdown());
      std::cerr << "navion config: wrote " << a->markdown << "\n";
      if (a->config.empty()) return 0;
    }
    const navion::golden::vio::VioConfig c = a->config.empty()
                                                 ? navion::golden::vio::VioConfig{}
                                                 : navion::golden::vio::load_vio_config(a->config);
    std::cout << c;
    return 0;
  };
}

}  // namespace

NAVION_REGISTER_COMMAND(config, "config",
                        "Check a configuration file and print every key, or write its reference",
                        setup);
