// Stage fc, golden: the frame-buffer format of navion/fc/fc_format.h
// written out block by block in plain integers (no streaming, no line
// buffers): 5-bit pixels (p >> 3), per 4x4 block min, threshold
// floor((min + max) / 2), one bit per pixel (p5 >= thr), packed as
// bits 15..0 pixels (bit 4 y + x), 20..16 min, 25..21 thr.
#include "kernel_stages.h"

namespace navion::stages {

namespace {

class GoldenFc final : public FrameCompressor {
 public:
  GoldenFc() : FrameCompressor("fc", "golden") {}
  void compress(const cv::Mat& img8, std::vector<word>& out) override {
    ++stats_.calls;
    const int brows = img8.rows / 4, bcols = img8.cols / 4;
    out.assign(static_cast<std::size_t>(brows) * bcols, word(0));
    for (int br = 0; br < brows; ++br)
      for (int bc = 0; bc < bcols; ++bc) {
        int p5[16], lo = 31, hi = 0;
        for (int k = 0; k < 16; ++k) {
          p5[k] = img8.at<std::uint8_t>(4 * br + k / 4, 4 * bc + k % 4) >> 3;
          lo = std::min(lo, p5[k]);
          hi = std::max(hi, p5[k]);
        }
        const int thr = (lo + hi) / 2;
        std::uint32_t bits = 0;
        for (int k = 0; k < 16; ++k)
          if (p5[k] >= thr) bits |= 1u << k;
        out[static_cast<std::size_t>(br) * bcols + bc] =
            word(static_cast<std::int64_t>(bits | (static_cast<std::uint32_t>(lo) << 16) |
                                           (static_cast<std::uint32_t>(thr) << 21)));
      }
  }
};

}  // namespace

std::shared_ptr<FrameCompressor> make_fc_golden() { return std::make_shared<GoldenFc>(); }

}  // namespace navion::stages
