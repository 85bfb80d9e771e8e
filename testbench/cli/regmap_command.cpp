// navion regmap: a configuration file as the writes of the chip's
// configuration port (register map: hls/chip, docs/chip/register_map.md),
// printed as CSV or written to a file; or the register map's Markdown page.
#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "navion/common/atomic_file.h"
#include "navion/chip/register_writes.h"
#include "navion/dataset/reader.h"
#include "navion/golden/vio/config.h"

namespace {

struct RegmapArgs {
  std::string config;
  std::string dataset;
  std::string out;
  std::string markdown;
};

navion::cli::Action setup(CLI::App& app) {
  auto a = std::make_shared<RegmapArgs>();
  app.add_option("--config", a->config,
                 "VIO configuration file (YAML, as navion run --config); default: the defaults");
  app.add_option("--dataset", a->dataset,
                 "Take the calibration from this EuRoC ASL sequence (default: EuRoC's)");
  app.add_option("--out", a->out, "Write the register writes (CSV) to this file instead of stdout");
  app.add_option("--markdown", a->markdown,
                 "Write the register map's Markdown page (docs/chip/register_map.md) to this file");
  return [a] {
    if (!a->markdown.empty()) {
      navion::write_file_atomic(a->markdown, navion::chip::register_map_markdown());
      std::cerr << "navion regmap: wrote " << a->markdown << "\n";
      if (a->config.empty() && a->out.empty()) return 0;
    }
    const navion::golden::vio::VioConfig config =
        a->config.empty() ? navion::golden::vio::VioConfig{}
                          : navion::golden::vio::load_vio_config(a->config);
    const navion::Calibration calibration =
        a->dataset.empty() ? navion::euroc_calibration()
                           : navion::dataset::read_sequence(a->dataset).calibration;
    const auto writes = navion::chip::register_writes(config, calibration);
    const std::string csv = navion::chip::register_writes_csv(writes);
    if (a->out.empty()) {
      std::cout << csv;
    } else {
      navion::write_file_atomic(a->out, csv);
      std::cerr << "navion regmap: " << writes.size() << " register writes to " << a->out << "\n";
    }
    return 0;
  };
}

}  // namespace

NAVION_REGISTER_COMMAND(regmap, "regmap",
                        "Print the chip's register writes for a configuration file", setup);
