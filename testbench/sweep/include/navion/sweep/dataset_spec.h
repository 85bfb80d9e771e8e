// A sweep's sequence: an EuRoC ASL folder, or a synthetic sequence
// "synth:PRESET:DURATION[:SEED]" (navion synth; generated once into the
// sweep's data folder before any run starts, so parallel runs never race on
// it).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace navion::sweep {

struct DatasetSpec {
  std::string spec;  // as given
  std::string name;  // folder name, or "easy-2s-seed1"
  bool synthetic = false;
  std::string preset;
  double duration_s = 0;
  std::uint64_t seed = 1;
  std::filesystem::path path;  // the folder (for a synthetic one: once generated)
};

// std::invalid_argument naming the spec on a bad one (unknown preset, a
// duration outside [0.05, 86400] s, a folder that does not exist).
DatasetSpec parse_dataset_spec(const std::string& spec);

// The same sequence with another seed (a synthetic one: its generator seed).
DatasetSpec with_seed(const DatasetSpec& d, std::uint64_t seed);

// Generates a synthetic sequence into data_dir/<name> unless it is there
// (its .complete marker); sets d.path. A folder sequence is left as it is.
void ensure_dataset(DatasetSpec& d, const std::filesystem::path& data_dir);

}  // namespace navion::sweep
