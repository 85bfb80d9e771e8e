// The golden back-end stage: the Smoother behind the stage interface.
#include "navion/golden/be/stage.h"

namespace navion::golden::be {

namespace {

class GoldenBackEnd final : public BackEnd {
 public:
  GoldenBackEnd(const BeParams& p, const VisionCamera& c, bool stereo)
      : BackEnd("golden"), s_(p, c, stereo) {}
  bool initialized() const override { return s_.initialized(); }
  void initialize(std::int64_t t_ns, const KeyframeState& x0, const Mat15& prior,
                  const std::vector<FeatureObservation>& features) override {
    s_.initialize(t_ns, x0, prior, features);
  }
  const KeyframeReport& add_keyframe(std::int64_t t_ns, const ife::Preintegration& pim,
                                     const std::vector<FeatureObservation>& features) override {
    ++stats_.calls;
    return s_.add_keyframe(t_ns, pim, features);
  }
  const KeyframeState& latest() const override { return s_.latest(); }
  const std::deque<KeyframeState>& states() const override { return s_.states(); }
  std::uint64_t first_id() const override { return s_.first_id(); }
  const KeyframeReport& report() const override { return s_.report(); }
  std::vector<MapPoint> take_finished_points() override { return s_.take_finished_points(); }
  std::vector<MapPoint> active_points() const override { return s_.active_points(); }
  bool supports_zupt() const override { return true; }
  void set_stationary(bool at_rest) override { s_.set_stationary(at_rest); }
  void set_zupt_params(const ZuptParams& p) override { s_.set_zupt_params(p); }
  bool add_observations(std::uint64_t kf,
                        const std::vector<FeatureObservation>& features) override {
    return s_.add_observations(kf, features);
  }
  bool latest_pose_covariance(Eigen::Matrix<double, 6, 6>& covariance) const override {
    return s_.pose_covariance(static_cast<int>(s_.states().size()) - 1, covariance);
  }

 private:
  Smoother s_;
};

}  // namespace

std::unique_ptr<BackEnd> golden_backend(const BeParams& params, const VisionCamera& camera,
                                        bool stereo) {
  return std::make_unique<GoldenBackEnd>(params, camera, stereo);
}

}  // namespace navion::golden::be
