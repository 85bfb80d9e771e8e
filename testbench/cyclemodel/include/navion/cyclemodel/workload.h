// The workload of the VFE blocks in one run, call by call: what each kernel
// call was given (features tracked, points matched, RANSAC iterations, ...)
// and, for an RTL stage, the clock cycles it took. Recorded by the stage
// decorators of workload_stages.h from a C-sim or RTL run; the cycle model
// (cycle_model.h) predicts cycles from it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <utility>
#include <string>
#include <vector>

namespace navion::cyclemodel {

// One kernel operation and the names of its workload features; feature 0 is
// always "calls" (1 per call), the model's constant term.
struct Operation {
  const char* name;   // "ft.track"
  const char* block;  // "ft"
  std::vector<const char*> features;
};

// Every operation the decorators record, in block order (ft, fd, ur, sm, gv,
// fc).
const std::vector<Operation>& operations();
// The operation called `name`; std::invalid_argument naming it otherwise.
const Operation& operation(const std::string& name);
// The blocks of operations() in order.
const std::vector<std::string>& blocks();

struct Call {
  std::string op;                // operations()[...].name
  std::uint64_t frame = 0;       // 0-based frame index of the call
  std::vector<double> features;  // as operation(op).features
  std::uint64_t cycles = 0;      // RTL clock cycles (0 for C-sim)
};

class WorkloadLog {
 public:
  void add(Call c);
  // A new frame starts (the FT pyramid of every frame).
  void next_frame() { ++frames_; }
  std::uint64_t frames() const { return frames_; }
  // Records what is still pending at the end of the run (the last frame's
  // fc calls); the recording stages set the finisher.
  void set_finisher(std::function<void()> f) { finisher_ = std::move(f); }
  void finish() {
    if (finisher_) finisher_();
  }
  const std::vector<Call>& calls() const { return calls_; }
  // Feature sums per operation over the run (what a linear model needs).
  std::map<std::string, std::vector<double>> sums() const;

  // workload.csv: "op,frame,cycles,f0,f1,..." one call a line (atomically).
  void write_csv(const std::filesystem::path& path) const;
  // Reads write_csv's file; a malformed line is an error naming the file and line.
  static WorkloadLog read_csv(const std::filesystem::path& path);

 private:
  std::vector<Call> calls_;
  std::uint64_t frames_ = 0;
  std::function<void()> finisher_;
};

}  // namespace navion::cyclemodel
