#include "navion/chip/chip_frontend.h"

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "navion/chip/chip_vfe_top.h"
#include "navion/ur/ur_grid.h"

namespace navion::chip {

namespace {

namespace kc = kernels::chip;
using golden::vfe::FrameOutput;

// The top holds the chip's memories: one front end at a time.
std::atomic<bool> g_in_use{false};

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("chip front end: " + what + " (the chip's fixed size)");
}

class ChipFrontEnd final : public golden::vfe::FrontEnd {
 public:
  ChipFrontEnd(const golden::vfe::VfeParams& params, const golden::PinholeRadtan& left,
               const golden::PinholeRadtan& right, const RegisterWords& words)
      : params_(params) {
    check_chip_vfe(params, left, right);
    if (g_in_use.exchange(true))
      throw std::logic_error("chip front end: one instance at a time (the top holds the chip)");
    const std::vector<kernels::ur::node> maps = chip_ur_maps(params, left, right, rectifier_);
    out_ = std::make_unique<kc::vfe_frame_out>();
    tracks_ = std::make_unique<kc::track_memory>();
    navion_chip_vfe_top(kc::kVfeOpConfigure, words.data(), maps.data(), 0, nullptr, nullptr,
                        nullptr, nullptr, nullptr);
    stats_.stage = "chip";
    stats_.implementation = "csim";
  }
  ~ChipFrontEnd() override { g_in_use = false; }
  ChipFrontEnd(const ChipFrontEnd&) = delete;
  ChipFrontEnd& operator=(const ChipFrontEnd&) = delete;

  const FrameOutput& process(std::int64_t t_ns, const cv::Mat& left, const cv::Mat& right,
                             const Eigen::Matrix3d& R_bprev_bcurr) override {
    check(left, "left");
    const bool stereo = params_.keyframe.stereo;
    if (stereo) {
      if (right.empty())
        throw std::invalid_argument("chip front end: the frame at " + std::to_string(t_ns) +
                                    " ns has no right image (stereo mode stores every pair)");
      check(right, "right");
    }
    if (frames_ > 0 && t_ns <= last_ns_)
      throw std::invalid_argument("chip front end: time stamp " + std::to_string(t_ns) +
                                  " ns does not follow the previous frame's " +
                                  std::to_string(last_ns_) + " ns");
    last_ns_ = t_ns;
    double R[9];
    for (int k = 0; k < 9; ++k) R[k] = R_bprev_bcurr(k / 3, k % 3);
    const cv::Mat l = left.isContinuous() ? left : left.clone();
    const cv::Mat r = stereo ? (right.isContinuous() ? right : right.clone()) : cv::Mat();
    // Mono: the top does not read the right frame.
    navion_chip_vfe_top(kc::kVfeOpFrame, nullptr, nullptr, t_ns, l.ptr<std::uint8_t>(),
                        stereo ? r.ptr<std::uint8_t>() : nullptr, R, out_.get(), tracks_.get());
    ++frames_;
    ++stats_.calls;
    if (out_->keyframe) ++keyframes_;
    convert(t_ns);
    return frame_;
  }
  const golden::vfe::StereoRectifier* rectifier() const override { return rectifier_.get(); }
  std::size_t keyframes() const override { return keyframes_; }
  std::vector<golden::vfe::StageStats> stage_stats() const override { return {stats_}; }

 private:
  void check(const cv::Mat& img, const char* which) const {
    if (img.type() != CV_8UC1 || img.cols != kc::kCols || img.rows != kc::kRows)
      throw std::invalid_argument(std::string("chip front end: the ") + which + " frame is " +
                                  std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                                  " of type " + std::to_string(img.type()) +
                                  "; expected 8-bit grey 752x480");
  }
  void convert(std::int64_t t_ns) { to_frame_output(t_ns, *out_, *tracks_, frame_); }

  golden::vfe::VfeParams params_;
  std::unique_ptr<golden::vfe::StereoRectifier> rectifier_;
  std::unique_ptr<kc::vfe_frame_out> out_;
  std::unique_ptr<kc::track_memory> tracks_;
  FrameOutput frame_;
  golden::vfe::StageStats stats_;
  std::size_t frames_ = 0, keyframes_ = 0;
  std::int64_t last_ns_ = 0;
};

}  // namespace

void check_chip_vfe(const golden::vfe::VfeParams& params, const golden::PinholeRadtan& left,
                    const golden::PinholeRadtan& right) {
  require(left.width == kc::kCols && left.height == kc::kRows &&
              (!params.keyframe.stereo || (right.width == kc::kCols && right.height == kc::kRows)),
          "frames must be 752 x 480");
  require(params.ft.levels == tops::kFtLevels, "vfe.ft.levels must be 3");
  require(params.ft.window == tops::kFtWindow, "vfe.ft.window must be 15");
  require(params.ft.max_iterations <= tops::kFtIterations, "vfe.ft.max_iterations must be <= 30");
  require(params.keyframe.max_features <= kc::kTracks, "vfe.keyframe.max_features must be <= 200");
  require(params.fd.grid_cols == tops::kFdGridCols && params.fd.grid_rows == tops::kFdGridRows,
          "vfe.fd.grid_cols / grid_rows must be 7 / 5");
  require(
      params.fd.max_candidates / (params.fd.grid_cols * params.fd.grid_rows) == tops::kFdPerCell,
      "vfe.fd.max_candidates must give 52 per cell");
  require(params.fd.block_size == 3, "vfe.fd.block_size must be 3");
  require(!params.fd.subpixel || params.fd.subpixel_half_window == tops::kFdRefineHalfWindow,
          "vfe.fd.subpixel_half_window must be 5");
  require(params.sm.template_cols == tops::kSmTemplateCols &&
              params.sm.template_rows == tops::kSmTemplateRows &&
              params.sm.search_cols == tops::kSmSearchCols &&
              params.sm.search_rows == tops::kSmSearchRows,
          "vfe.sm template 51 x 5 and search 421 x 5");
  require(params.gv.max_iterations <= tops::kGvMaxIterations,
          "vfe.gv.max_iterations must be <= 100");
}

std::vector<kernels::ur::node> chip_ur_maps(
    const golden::vfe::VfeParams& params, const golden::PinholeRadtan& left,
    const golden::PinholeRadtan& right, std::unique_ptr<golden::vfe::StereoRectifier>& rectifier) {
  std::vector<kernels::ur::node> maps(4 * tops::kUrNodes);
  if (params.keyframe.stereo) {
    rectifier = std::make_unique<golden::vfe::StereoRectifier>(left, right, params.ur);
    const auto& r = rectifier->rectification();
    const test::UrGrid gl = test::ur_grid(left, r.R_rl_c0, r.K_left, tops::kUrGrid);
    const test::UrGrid gr = test::ur_grid(right, r.R_rr_c1, r.K_right, tops::kUrGrid);
    for (int k = 0; k < tops::kUrNodes; ++k) {
      maps[k] = gl.x[k];
      maps[tops::kUrNodes + k] = gl.y[k];
      maps[2 * tops::kUrNodes + k] = gr.x[k];
      maps[3 * tops::kUrNodes + k] = gr.y[k];
    }
  }
  return maps;
}

namespace {
golden::vfe::RansacResult ransac(const kc::ransac_out& r, bool unit) {
  golden::vfe::RansacResult g;
  g.status = static_cast<golden::vfe::RansacStatus>(r.status);
  g.inlier_count = r.inliers;
  g.iterations = r.iterations;
  g.translation = Eigen::Vector3d(r.t[0], r.t[1], r.t[2]) / 65536.0;
  if (unit && g.translation.norm() > 0) g.translation.normalize();
  return g;
}
}  // namespace

void to_frame_output(std::int64_t t_ns, const kc::vfe_frame_out& o, const kc::track_memory& t,
                     FrameOutput& f) {
  f.timestamp_ns = t_ns;
  f.keyframe = o.keyframe;
  f.status = static_cast<golden::vfe::FrameStatus>(o.status);
  f.tracked = o.tracked;
  f.lost = o.lost;
  f.mono = ransac(o.mono, true);
  f.stereo = ransac(o.stereo, false);
  f.mono_removed = o.mono_removed;
  f.stereo_removed = o.stereo_removed;
  f.aged_out = o.aged_out;
  f.detected = o.detected;
  f.detect_status =
      o.detect_ok ? golden::vfe::DetectStatus::kOk : golden::vfe::DetectStatus::kNoCandidates;
  f.predetected = o.predetected;
  if (o.keyframe)
    for (int k = 0; k < 9; ++k) f.R_ckf_c(k / 3, k % 3) = o.R_ckf_c[k];
  f.features.clear();
  for (int i = 0; i < t.count; ++i) {
    golden::vfe::Observation b;
    b.id = t.id[i];
    b.px =
        cv::Point2f(static_cast<float>(t.x[i].to_double()), static_cast<float>(t.y[i].to_double()));
    b.xn = Eigen::Vector2d(o.xn[2 * i], o.xn[2 * i + 1]);
    b.age = t.age[i];
    if (o.keyframe) {
      golden::vfe::StereoPoint& s = b.stereo;
      s.status = static_cast<golden::vfe::StereoStatus>(t.st_status[i]);
      s.left_rect = Eigen::Vector2d(t.st_left[2 * i], t.st_left[2 * i + 1]);
      s.right_rect = Eigen::Vector2d(t.st_right[2 * i], t.st_right[2 * i + 1]);
      s.disparity = t.st_disparity[i];
      s.depth = t.st_depth[i];
      s.p_c0 = Eigen::Vector3d(t.st_p[3 * i], t.st_p[3 * i + 1], t.st_p[3 * i + 2]);
    }
    f.features.push_back(b);
  }
}

ChipRun chip_run(const golden::vio::VioConfig& config, const Calibration& calibration) {
  golden::vio::VioConfig c = config;
  c.vfe.ur.binary32 = true;
  // Round the calibration to its registers first, then derive the
  // rectification from the rounded one.
  ChipSettings first = chip_settings(c, calibration);
  decode_registers(apply_writes(register_writes(first)), first);
  ChipRun run;
  run.settings = chip_settings(c, first.calibration);
  run.words = apply_writes(register_writes(run.settings));
  decode_registers(run.words, run.settings);
  return run;
}

std::unique_ptr<golden::vfe::FrontEnd> make_chip_frontend(const golden::vfe::VfeParams& params,
                                                          const golden::PinholeRadtan& left,
                                                          const golden::PinholeRadtan& right,
                                                          const RegisterWords& words) {
  return std::make_unique<ChipFrontEnd>(params, left, right, words);
}

golden::vfe::FrontEndFactory chip_frontend_factory(const RegisterWords& words) {
  return [words](const golden::vfe::VfeParams& params, const golden::PinholeRadtan& left,
                 const golden::PinholeRadtan& right) {
    return make_chip_frontend(params, left, right, words);
  };
}

}  // namespace navion::chip
