// Stage be, C simulation: the BE tops compiled natively (be_adapter.h).
#include "be_adapter.h"

namespace navion::stages {

std::unique_ptr<golden::be::BackEnd> make_be_csim(const golden::be::BeParams& p,
                                                  const golden::be::VisionCamera& c, bool stereo) {
  return std::make_unique<be_adapter::KernelBackEnd<be_adapter::BeCsim>>(p, c, stereo);
}

}  // namespace navion::stages
