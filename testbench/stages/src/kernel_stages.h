// Shared pieces of the kernel adapters: the frame-buffer compressor (stage
// fc), the checks of the VFE parameters against the tops' fixed sizes, and
// the makers of every adapter (one source file per stage and implementation).
//
// Conversions between golden's types and the kernels' interfaces, each
// written once here or in the stage's adapter header:
//   pixels      cv::Mat 8-bit grey, continuous, 752 x 480 (the tops' frame)
//               -> const uint8_t* in raster order
//   frames      compressed frame buffers, kernels::fc::word (26 bits per 4x4
//               block, navion/fc/fc_format.h), made by stage fc
//   positions   float/double pixels -> fixed<20,12> SAT, TRN (the kernels'
//               coord: 8 fraction bits = 1/256 px, +-2048 px), truncated
//               towards -inf; back with to_double() (exact)
//   see ft_adapter.h, fd_adapter.h, ur_adapter.h, sm_adapter.h and
//   gv_adapter.h for the stage-specific raw parameters and results.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "navion/fc/fc_tops.h"
#include "navion/golden/vfe/stages.h"
#include "navion/stages/registry.h"

namespace navion::stages {

using kernels::fc::word;
inline constexpr int kRows = tops::kFrameRows;  // 480: every full-size top's frame
inline constexpr int kCols = tops::kFrameCols;  // 752
inline constexpr int kWords = tops::kFrameBlocks;

// Stage fc: 8-bit frame -> compressed frame buffer.
class FrameCompressor : public golden::vfe::Stage {
 public:
  using Stage::Stage;
  virtual void compress(const cv::Mat& img8, std::vector<word>& out) = 0;
};

std::shared_ptr<FrameCompressor> make_fc_golden();
std::shared_ptr<FrameCompressor> make_fc_csim();
std::shared_ptr<FrameCompressor> make_fc_rtl();

using golden::vfe::StageContext;
std::unique_ptr<golden::vfe::TrackStage> make_ft_csim(const StageContext& c);
std::unique_ptr<golden::vfe::TrackStage> make_ft_rtl(const StageContext& c);
std::unique_ptr<golden::vfe::DetectStage> make_fd_csim(const StageContext& c);
std::unique_ptr<golden::vfe::DetectStage> make_fd_rtl(const StageContext& c);
std::unique_ptr<golden::vfe::RectifyStage> make_ur_csim(const StageContext& c,
                                                        std::shared_ptr<FrameCompressor> fc);
std::unique_ptr<golden::vfe::RectifyStage> make_ur_rtl(const StageContext& c,
                                                       std::shared_ptr<FrameCompressor> fc);
std::unique_ptr<golden::vfe::MatchStage> make_sm_csim(const StageContext& c,
                                                      std::shared_ptr<FrameCompressor> fc);
std::unique_ptr<golden::vfe::MatchStage> make_sm_rtl(const StageContext& c,
                                                     std::shared_ptr<FrameCompressor> fc);
std::unique_ptr<golden::vfe::VerifyStage> make_gv_csim(const StageContext& c);
std::unique_ptr<golden::vfe::VerifyStage> make_gv_rtl(const StageContext& c);

// StageError "stage ft=csim: <what> (the kernel's top is built for it)" unless ok.
void require(bool ok, const char* stage, const char* impl, const std::string& what);
// The frame the tops are built for (752 x 480).
void require_frame(const golden::PinholeRadtan& cam, const char* stage, const char* impl);
// The pixels of an 8-bit frame in raster order (a copy when not continuous).
const std::uint8_t* raster(const cv::Mat& img8, cv::Mat& scratch);

}  // namespace navion::stages
