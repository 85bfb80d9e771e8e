// The makers of the IFE and BE stage adapters (one source file per stage and
// implementation) and the conversions between golden's types and the BE and
// IFE tops' structs, written once here:
//   states     golden::be::KeyframeState <-> kernels::be::kf_state<double>
//              (R row-major; t_ns kept by the adapter)
//   preint     golden::ife::Preintegration <-> kernels::ife::preint<double>
//              (every matrix row-major; exact copies)
//   camera     golden::be::VisionCamera -> kernels::be::vision_camera
//   params     golden::be::BeParams + the preintegration's ImuParams ->
//              kernels::be::be_params; BeParams' solver and step-control
//              fields -> kernels::be::step_params; ImuParams ->
//              kernels::ife::imu_params
//              (max_gap as llround(max_gap 1e9) ns)
//   samples    IMU samples in double -> float (the IFE top's input width)
#pragma once

#include <memory>

#include "navion/be/be_tops.h"
#include "navion/ife/ife_tops.h"
#include "navion/golden/be/stage.h"
#include "navion/golden/ife/stage.h"
#include "navion/stages/registry.h"

namespace navion::stages {

std::unique_ptr<golden::ife::PreintegrationStage> make_ife_csim(const golden::ife::ImuParams& p);
std::unique_ptr<golden::ife::PreintegrationStage> make_ife_rtl(const golden::ife::ImuParams& p);
std::unique_ptr<golden::be::BackEnd> make_be_csim(const golden::be::BeParams& p,
                                                  const golden::be::VisionCamera& c, bool stereo);
std::unique_ptr<golden::be::BackEnd> make_be_rtl(const golden::be::BeParams& p,
                                                 const golden::be::VisionCamera& c, bool stereo);

tops::be_state to_kernel(const golden::be::KeyframeState& s);
golden::be::KeyframeState from_kernel(const tops::be_state& k, std::int64_t t_ns);
tops::be_preint to_kernel(const golden::ife::Preintegration& p);
void from_kernel(const tops::ife_preint& k, golden::ife::Preintegration& p);
tops::be_camera to_kernel(const golden::be::VisionCamera& c);
// The vision and solver fields (the IMU fields come from each keyframe's
// preintegration: to_kernel_imu).
tops::be_params to_kernel(const golden::be::BeParams& p, bool stereo);
void to_kernel_imu(const golden::ife::ImuParams& imu, tops::be_params& k);
tops::be_step_params to_kernel_step(const golden::be::BeParams& p);
tops::ife_params to_kernel(const golden::ife::ImuParams& p);

}  // namespace navion::stages
