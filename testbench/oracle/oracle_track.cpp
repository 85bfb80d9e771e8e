// The FT oracle (oracle.h): true projections of each track's scene point.
#include <bit>
#include <random>
#include <unordered_map>

#include "navion/oracle/oracle.h"

namespace navion::oracle {

namespace {

using golden::vfe::TrackInfo;
using golden::vfe::TrackStatus;

class OracleTrack final : public golden::vfe::TrackStage {
 public:
  OracleTrack(std::shared_ptr<const SyntheticTruth> truth, const golden::vfe::StageContext& c,
              const OracleOptions& o)
      : TrackStage("ft", "oracle"),
        truth_(std::move(truth)),
        border_(0.5 * (c.params.ft.window - 1)),
        sigma_(o.pixel_sigma),
        rng_(o.seed) {}

  void set_frame_time(std::int64_t t_ns) override { next_t_ns_ = t_ns; }

  void new_frame(const cv::Mat& /*left8*/) override {
    ++stats_.calls;
    prev_t_ns_ = curr_t_ns_;
    curr_t_ns_ = next_t_ns_;
  }

  void track(std::span<const cv::Point2f> prev, std::span<cv::Point2f> next,
             std::span<TrackInfo> info) override {
    std::unordered_map<std::uint64_t, Eigen::Vector3d> kept;
    kept.reserve(prev.size());
    std::normal_distribution<double> noise(0.0, 1.0);
    for (std::size_t i = 0; i < prev.size(); ++i) {
      info[i] = TrackInfo{};
      // A track returned by the last call keeps its point; a new one (FD's)
      // gets the scene point its pixel sees in the previous frame.
      std::optional<Eigen::Vector3d> p_w;
      if (const auto it = points_.find(key(prev[i])); it != points_.end()) {
        p_w = it->second;
      } else {
        p_w = truth_->ray_cast_pixel(0, prev_t_ns_, {prev[i].x, prev[i].y});
      }
      Eigen::Vector2d px = Eigen::Vector2d::Zero();
      const SyntheticTruth::Visibility v = p_w ? truth_->visible(0, curr_t_ns_, *p_w, border_, px)
                                               : SyntheticTruth::Visibility::kOutside;
      if (v != SyntheticTruth::Visibility::kVisible) {
        info[i].status = v == SyntheticTruth::Visibility::kOccluded ? TrackStatus::kMismatch
                                                                    : TrackStatus::kOutOfBounds;
        next[i] = prev[i];
        continue;
      }
      if (sigma_ > 0) px += sigma_ * Eigen::Vector2d(noise(rng_), noise(rng_));
      next[i] = cv::Point2f(static_cast<float>(px.x()), static_cast<float>(px.y()));
      info[i].status = TrackStatus::kTracked;
      kept[key(next[i])] = *p_w;
    }
    points_.swap(kept);
  }

 private:
  static std::uint64_t key(const cv::Point2f& p) {
    return (static_cast<std::uint64_t>(std::bit_cast<std::uint32_t>(p.x)) << 32) |
           std::bit_cast<std::uint32_t>(p.y);
  }
  std::shared_ptr<const SyntheticTruth> truth_;
  double border_;
  double sigma_;
  std::mt19937_64 rng_;
  std::int64_t next_t_ns_ = 0, prev_t_ns_ = 0, curr_t_ns_ = 0;
  std::unordered_map<std::uint64_t, Eigen::Vector3d> points_;  // by the pixel returned last
};

}  // namespace

std::unique_ptr<golden::vfe::TrackStage> make_ft_oracle(std::shared_ptr<const SyntheticTruth> truth,
                                                        const golden::vfe::StageContext& context,
                                                        const OracleOptions& options) {
  return std::make_unique<OracleTrack>(std::move(truth), context, options);
}

}  // namespace navion::oracle
