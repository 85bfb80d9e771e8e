#include "navion/cyclemodel/workload_stages.h"

#include <cmath>
#include <utility>
#include <vector>

namespace navion::cyclemodel {
namespace {

namespace vfe = golden::vfe;

// What the decorators share: the log, and the stages the others use (fc),
// whose calls and cycles are read at every new frame.
struct Recorder {
  WorkloadLog* log = nullptr;  // outlives the stages' calls (the factory holds it)
  std::vector<std::shared_ptr<vfe::Stage>> extra;
  std::uint64_t extra_calls = 0, extra_cycles = 0;

  void flush_extra() {
    std::uint64_t calls = 0, cycles = 0;
    for (const auto& s : extra) {
      const vfe::StageStats st = s->stats();
      calls += st.calls;
      cycles += st.cycles;
    }
    if (calls > extra_calls) {
      const std::uint64_t frame = log->frames() > 0 ? log->frames() - 1 : 0;
      log->add({"fc.compress",
                frame,
                {static_cast<double>(calls - extra_calls)},
                cycles - extra_cycles});
    }
    extra_calls = calls;
    extra_cycles = cycles;
  }
  void add(const char* op, std::vector<double> features, std::uint64_t cycles) {
    const std::uint64_t frame = log->frames() > 0 ? log->frames() - 1 : 0;
    log->add({op, frame, std::move(features), cycles});
  }
};

// The cycles a call of `inner` took, with the decorator's own stats kept
// equal to inner's calls and cycles (max_cycles: the decorator's frames).
template <class Base>
class Recording : public Base {
 public:
  Recording(std::unique_ptr<Base> inner, std::shared_ptr<Recorder> rec)
      : Base(inner->stats().stage.c_str(), inner->stats().implementation.c_str()),
        inner_(std::move(inner)),
        rec_(std::move(rec)) {}

 protected:
  template <class F>
  auto timed(std::uint64_t& cycles, F&& f) {
    const std::uint64_t before = inner_->stats().cycles;
    struct Sync {
      Recording* self;
      std::uint64_t before;
      std::uint64_t& cycles;
      ~Sync() {
        const vfe::StageStats s = self->inner_->stats();
        cycles = s.cycles - before;
        self->add_cycles(cycles);
        self->stats_.calls = s.calls;
      }
    } sync{this, before, cycles};
    return f(*inner_);
  }
  std::unique_ptr<Base> inner_;
  std::shared_ptr<Recorder> rec_;
};

class TrackRec final : public Recording<vfe::TrackStage> {
 public:
  TrackRec(std::unique_ptr<vfe::TrackStage> inner, std::shared_ptr<Recorder> rec,
           int max_iterations)
      : Recording(std::move(inner), std::move(rec)), max_iterations_(max_iterations) {}
  void new_frame(const cv::Mat& left8) override {
    rec_->log->next_frame();
    rec_->flush_extra();
    std::uint64_t c = 0;
    timed(c, [&](vfe::TrackStage& s) { s.new_frame(left8); });
    rec_->add("ft.pyramid", {1}, c);
  }
  void track(std::span<const cv::Point2f> prev, std::span<cv::Point2f> next,
             std::span<vfe::TrackInfo> info) override {
    // The predictions on entry: how far LK moved each tracked feature from
    // its prediction drives its Gauss-Newton iterations.
    predicted_.assign(next.begin(), next.end());
    std::uint64_t c = 0;
    timed(c, [&](vfe::TrackStage& s) { s.track(prev, next, info); });
    double tracked = 0, correction = 0;
    for (std::size_t i = 0; i < next.size() && i < info.size(); ++i) {
      if (info[i].status != vfe::TrackStatus::kTracked) continue;
      tracked += 1;
      correction += std::hypot(next[i].x - predicted_[i].x, next[i].y - predicted_[i].y);
    }
    const double points = static_cast<double>(prev.size());
    rec_->add("ft.track", {1, points, tracked, correction, points * max_iterations_}, c);
  }

 private:
  int max_iterations_;  // ft.max_iterations: the iterations' cap per level
  std::vector<cv::Point2f> predicted_;
};

class DetectRec final : public Recording<vfe::DetectStage> {
 public:
  using Recording::Recording;
  vfe::DetectStatus detect(const cv::Mat& left8) override {
    std::uint64_t c = 0;
    const vfe::DetectStatus r = timed(c, [&](vfe::DetectStage& s) { return s.detect(left8); });
    rec_->add("fd.detect", {1}, c);
    return r;
  }
  std::vector<cv::Point2f> select(const cv::Mat& left8, std::span<const cv::Point2f> existing,
                                  int needed) override {
    std::uint64_t c = 0;
    std::vector<cv::Point2f> r =
        timed(c, [&](vfe::DetectStage& s) { return s.select(left8, existing, needed); });
    rec_->add("fd.select",
              {1, static_cast<double>(existing.size()), static_cast<double>(needed),
               static_cast<double>(r.size())},
              c);
    return r;
  }
};

class RectifyRec final : public Recording<vfe::RectifyStage> {
 public:
  using Recording::Recording;
  void rectify(const cv::Mat& left8, const cv::Mat& right8, cv::Mat& left_rect,
               cv::Mat& right_rect) override {
    std::uint64_t c = 0;
    timed(c, [&](vfe::RectifyStage& s) { s.rectify(left8, right8, left_rect, right_rect); });
    rec_->add("ur.rectify", {1, right8.empty() ? 0.0 : 1.0}, c);
  }
};

class MatchRec final : public Recording<vfe::MatchStage> {
 public:
  using Recording::Recording;
  void set_pair(const cv::Mat& left_rect, const cv::Mat& right_rect) override {
    std::uint64_t c = 0;
    timed(c, [&](vfe::MatchStage& s) { s.set_pair(left_rect, right_rect); });
    rec_->add("sm.set_pair", {1}, c);
  }
  void match(std::span<const Eigen::Vector2d> left_px, std::span<vfe::StereoPoint> out) override {
    std::uint64_t c = 0;
    timed(c, [&](vfe::MatchStage& s) { s.match(left_px, out); });
    rec_->add("sm.match", {1, static_cast<double>(left_px.size())}, c);
  }
};

class VerifyRec final : public Recording<vfe::VerifyStage> {
 public:
  using Recording::Recording;
  vfe::RansacResult mono(std::span<const Eigen::Vector3d> f_prev,
                         std::span<const Eigen::Vector3d> f_curr,
                         const Eigen::Matrix3d& R_curr_prev) override {
    std::uint64_t c = 0;
    vfe::RansacResult r =
        timed(c, [&](vfe::VerifyStage& s) { return s.mono(f_prev, f_curr, R_curr_prev); });
    rec_->add("gv.mono", {1, static_cast<double>(f_prev.size()), static_cast<double>(r.iterations)},
              c);
    return r;
  }
  vfe::RansacResult stereo(std::span<const Eigen::Vector3d> p_prev,
                           std::span<const Eigen::Vector3d> p_curr,
                           const Eigen::Matrix3d& R_curr_prev) override {
    std::uint64_t c = 0;
    vfe::RansacResult r =
        timed(c, [&](vfe::VerifyStage& s) { return s.stereo(p_prev, p_curr, R_curr_prev); });
    rec_->add("gv.stereo",
              {1, static_cast<double>(p_prev.size()), static_cast<double>(r.iterations)}, c);
    return r;
  }
};

template <class Rec, class Base>
void wrap(std::unique_ptr<Base>& s, const std::shared_ptr<Recorder>& rec) {
  if (s) s = std::make_unique<Rec>(std::move(s), rec);
}

}  // namespace

golden::vfe::StageFactory recording_factory(golden::vfe::StageFactory inner,
                                            std::shared_ptr<WorkloadLog> log) {
  return [inner = std::move(inner), log = std::move(log)](const vfe::StageContext& c) {
    vfe::VfeStages s = inner ? inner(c) : vfe::VfeStages{};
    auto rec = std::make_shared<Recorder>();
    rec->log = log.get();
    rec->extra = s.extra;
    if (s.ft) s.ft = std::make_unique<TrackRec>(std::move(s.ft), rec, c.params.ft.max_iterations);
    wrap<DetectRec>(s.fd, rec);
    wrap<RectifyRec>(s.ur, rec);
    wrap<MatchRec>(s.sm, rec);
    wrap<VerifyRec>(s.gv, rec);
    // The last frame's fc calls: recorded when the log's owner calls finish().
    log->set_finisher([rec] { rec->flush_extra(); });
    return s;
  };
}

}  // namespace navion::cyclemodel
