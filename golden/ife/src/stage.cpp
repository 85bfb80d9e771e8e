// The golden IFE stage: one Preintegration appended by integrate_interval.
#include "navion/golden/ife/stage.h"

namespace navion::golden::ife {

namespace {

class GoldenPreintegration final : public PreintegrationStage {
 public:
  explicit GoldenPreintegration(const ImuParams& p) : PreintegrationStage("golden"), pim_(p) {}
  void reset(const Vec3& bg, const Vec3& ba) override { pim_.reset(bg, ba); }
  void integrate(std::span<const ImuSample> samples, std::int64_t t_begin_ns,
                 std::int64_t t_end_ns) override {
    integrate_interval(pim_, samples, t_begin_ns, t_end_ns);
  }
  const Preintegration& current() override { return pim_; }
  const Preintegration& keyframe() override {
    ++stats_.calls;
    return pim_;
  }

 private:
  Preintegration pim_;
};

}  // namespace

std::unique_ptr<PreintegrationStage> golden_preintegration(const ImuParams& params) {
  return std::make_unique<GoldenPreintegration>(params);
}

}  // namespace navion::golden::ife
