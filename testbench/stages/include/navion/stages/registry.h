// Stage implementations of the VFE by name: golden | csim | rtl per stage.
//
//   golden  the floating-point modules of golden/vfe
//   csim    the fixed-point kernels of hls/ (hls/<blk>/tops/*_top.cpp compiled
//           natively), through the adapters of this library
//   rtl     the same tops as rtl_gen's Verilog, Verilated (the
//           full-size models of hls/<blk> (ft_track, fd_detect, ...); built into navion
//           with -DNAVION_RTL_STAGES=ON). RTL stages count clock cycles.
//
// Stages: ft fd ur sm gv (VisionFrontEnd's stages) and fc, the compression
// of the frame buffers that the csim/rtl UR and SM read (FT's kernel
// compresses level 0 of its pyramid itself), ife (the IFE preintegration
// top: golden, csim, rtl with the IFE's Verilated model) and be (the BE tops:
// golden, csim, rtl with the BE tops' Verilated models, built with
// -DNAVION_BE_WINDOW_RTL=ON).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "navion/golden/vfe/stages.h"
#include "navion/golden/vio/config.h"
#include "navion/golden/vio/pipeline.h"
#include "navion/oracle/oracle.h"
#include "navion/oracle/synthetic_truth.h"

namespace navion::stages {

// A stage selection that this program cannot run; what() names the stage,
// the implementation and the reason.
class StageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Is `implementation` of `stage` built into this program?
bool available(const std::string& stage, const std::string& implementation);
// Every (stage, implementation) pair built in, e.g. for `navion info`.
std::vector<std::string> available_list();

// What the oracle stages (ft, sm, imu, init =oracle; navion/oracle) are made
// from: the sequence's ground truth, null when the sequence is not one the
// run generated (an oracle then is a StageError naming it and `dataset`).
struct OracleContext {
  std::shared_ptr<const oracle::SyntheticTruth> truth;
  std::string dataset;  // the sequence, for the error
  oracle::OracleOptions options;
};

// Checks the selection (StageError naming the first stage that cannot run)
// and returns the factory VisionFrontEnd builds its stages with. The kernel
// adapters check the VFE parameters against their tops' fixed sizes when the
// front end is built (StageError naming the parameter).
golden::vfe::StageFactory make_vfe_stages(const golden::vio::StageSelection& selection,
                                          const OracleContext* oracle = nullptr);

// make_vfe_stages plus the IFE and BE factories of the selection (null when
// golden) and the true first state of init=oracle: what VioPipeline /
// run_vio take. imu=oracle is the caller's: it replaces the sequence's IMU
// samples (oracle::ideal_imu).
golden::vio::PipelineStages make_pipeline_stages(const golden::vio::StageSelection& selection,
                                                 const OracleContext* oracle = nullptr);

// True when every stage of the selection is golden (no factory needed).
bool all_golden(const golden::vio::StageSelection& selection);

// RTL clock cycles of one keyframe of the back end (be=rtl), by top; zero
// for be=csim. The stage's stats() hold their sum over the run (cycles) and
// the largest keyframe's (max_cycles).
struct BeCycles {
  std::uint64_t linearize = 0, step = 0, retract = 0, marginalize = 0, predict = 0;
  std::uint64_t total() const { return linearize + step + retract + marginalize + predict; }
};
class BeCycleSource {
 public:
  virtual ~BeCycleSource() = default;
  virtual const BeCycles& cycles() const = 0;  // of the latest keyframe
};
// The latest keyframe's cycles of a be=csim / be=rtl back end; null for
// golden's.
inline const BeCycles* be_cycles(const golden::be::BackEnd& be) {
  const auto* s = dynamic_cast<const BeCycleSource*>(&be);
  return s ? &s->cycles() : nullptr;
}

}  // namespace navion::stages
