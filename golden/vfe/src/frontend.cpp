#include "navion/golden/vfe/frontend.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace navion::golden::vfe {

const char* to_string(FrameStatus s) {
  switch (s) {
    case FrameStatus::kOk:
      return "ok";
    case FrameStatus::kAllTracksLost:
      return "all tracks lost";
    case FrameStatus::kNoFeatures:
      return "no features";
  }
  return "?";
}

VisionFrontEnd::VisionFrontEnd(const VfeParams& params, const PinholeRadtan& left,
                               const PinholeRadtan& right, const StageFactory& stages)
    : params_(params), left_(left), right_(right), R_b_c_(left.T_b_c.rotation()) {
  if (params_.keyframe.stereo)
    rectifier_ = std::make_unique<StereoRectifier>(left_, right_, params_.ur);
  const StageContext ctx{params_, left_, right_, rectifier_.get()};
  if (stages) stages_ = stages(ctx);
  if (!stages_.ft) stages_.ft = golden_ft(ctx);
  if (!stages_.fd) stages_.fd = golden_fd(ctx);
  if (!stages_.gv) stages_.gv = golden_gv(ctx);
  if (params_.keyframe.stereo) {
    if (!stages_.ur) stages_.ur = golden_ur(ctx);
    if (!stages_.sm) stages_.sm = golden_sm(ctx);
  } else {
    stages_.ur.reset();
    stages_.sm.reset();
  }
  tracks_.reserve(static_cast<std::size_t>(params_.keyframe.max_features));
}

std::vector<StageStats> VisionFrontEnd::stage_stats() const {
  std::vector<StageStats> s{stages_.ft->stats(), stages_.fd->stats()};
  if (stages_.ur) s.push_back(stages_.ur->stats());
  if (stages_.sm) s.push_back(stages_.sm->stats());
  s.push_back(stages_.gv->stats());
  for (const auto& e : stages_.extra) s.push_back(e->stats());
  return s;
}

const FrameOutput& VisionFrontEnd::process(std::int64_t timestamp_ns, const cv::Mat& left,
                                           const cv::Mat& right,
                                           const Eigen::Matrix3d& R_bprev_bcurr) {
  const auto check = [&](const cv::Mat& img, const PinholeRadtan& cam, const char* which) {
    if (img.type() != CV_8UC1 || img.cols != cam.width || img.rows != cam.height)
      throw std::invalid_argument(
          std::string("VisionFrontEnd::process: the ") + which + " frame at " +
          std::to_string(timestamp_ns) + " ns is " + std::to_string(img.cols) + "x" +
          std::to_string(img.rows) + " with " + std::to_string(img.channels()) +
          " channel(s) and depth " + std::to_string(img.depth()) + "; expected 8-bit grey " +
          std::to_string(cam.width) + "x" + std::to_string(cam.height));
  };
  check(left, left_, "left");
  if (params_.keyframe.stereo && !right.empty()) check(right, right_, "right");
  if (!first_ && timestamp_ns <= last_ns_)
    throw std::invalid_argument(
        "VisionFrontEnd::process: time stamp " + std::to_string(timestamp_ns) +
        " ns does not follow the previous frame's " + std::to_string(last_ns_) + " ns");
  last_ns_ = timestamp_ns;
  out_.timestamp_ns = timestamp_ns;
  out_.keyframe = false;
  out_.tracked = out_.lost = 0;
  out_.mono = out_.stereo = RansacResult{};
  out_.mono_removed = out_.stereo_removed = out_.aged_out = out_.detected = 0;
  out_.detect_status = DetectStatus::kOk;

  const auto for_each_stage = [&](auto&& f) {
    f(*stages_.ft);
    f(*stages_.fd);
    f(*stages_.gv);
    if (stages_.ur) f(*stages_.ur);
    if (stages_.sm) f(*stages_.sm);
    for (const auto& e : stages_.extra) f(*e);
  };
  for_each_stage([&](Stage& st) {
    st.begin_frame();
    st.set_frame_time(timestamp_ns);
  });
  stages_.ft->new_frame(left);
  const std::size_t before = tracks_.size();
  // A keyframe when the interval has passed (1 ms of time-stamp jitter
  // allowed) or too few features remain after FT. The interval is known from
  // the time stamp alone, so FD's candidate list of such a frame starts
  // before FT (pre-detection: the two run side by side in the chip); a
  // keyframe forced by the track count detects after FT.
  const auto interval_ns =
      static_cast<std::int64_t>(std::min(1e9, params_.keyframe.interval) * 1e9);
  const bool interval_kf = first_ || timestamp_ns - last_kf_ns_ >= interval_ns - 1'000'000;
  if (interval_kf) {
    out_.detect_status = stages_.fd->detect(left);
    out_.predetected = true;
  } else {
    out_.predetected = false;
  }
  bool kf = first_;
  if (!first_) {
    // Camera rotation between the frames: R_cprev_ccurr = R_c_b R_bprev_bcurr R_b_c.
    const Eigen::Matrix3d R_cprev_ccurr = R_b_c_.transpose() * R_bprev_bcurr * R_b_c_;
    R_ckf_c_ = R_ckf_c_ * R_cprev_ccurr;
    track(R_cprev_ccurr.transpose());
    kf = interval_kf || static_cast<int>(tracks_.size()) < params_.keyframe.min_tracked;
  }
  if (kf) {
    if (!out_.predetected) out_.detect_status = stages_.fd->detect(left);
    keyframe(left, right);
  }
  for_each_stage([](Stage& st) { st.end_frame(); });
  first_ = false;

  out_.features.clear();
  for (const Track& t : tracks_)
    out_.features.push_back({t.id, t.px, left_.pixel_to_normalized({t.px.x, t.px.y}), t.age,
                             kf ? t.stereo : StereoPoint{}});
  if (tracks_.empty()) {
    out_.status = FrameStatus::kNoFeatures;
  } else if (before > 0 && out_.tracked == 0) {
    out_.status = FrameStatus::kAllTracksLost;
  } else {
    out_.status = FrameStatus::kOk;
  }
  return out_;
}

void VisionFrontEnd::track(const Eigen::Matrix3d& R_curr_prev) {
  const std::size_t n = tracks_.size();
  if (n == 0) return;
  prev_pts_.resize(n);
  next_pts_.resize(n);
  info_.resize(n);
  for (std::size_t i = 0; i < n; ++i) prev_pts_[i] = tracks_[i].px;
  if (params_.ft.gyro_prediction) {
    predict_from_rotation(left_, R_curr_prev, prev_pts_, next_pts_);
  } else {
    next_pts_ = prev_pts_;
  }
  stages_.ft->track(prev_pts_, next_pts_, info_);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (info_[i].status != TrackStatus::kTracked) continue;
    tracks_[kept] = tracks_[i];
    tracks_[kept].px = next_pts_[i];
    ++kept;
  }
  out_.tracked = static_cast<int>(kept);
  out_.lost = static_cast<int>(n - kept);
  tracks_.resize(kept);
}

void VisionFrontEnd::remove_flagged(const std::vector<std::size_t>& index,
                                    const std::vector<std::uint8_t>& inlier, int& removed) {
  std::vector<std::uint8_t> drop(tracks_.size(), 0);
  for (std::size_t k = 0; k < index.size(); ++k)
    if (!inlier[k]) drop[index[k]] = 1;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < tracks_.size(); ++i)
    if (!drop[i]) tracks_[kept++] = tracks_[i];
  removed = static_cast<int>(tracks_.size() - kept);
  tracks_.resize(kept);
}

// SM of the tracks from `first` on, at their rectified left positions.
void VisionFrontEnd::triangulate(std::size_t first, const cv::Mat& right) {
  if (!stages_.sm || first >= tracks_.size()) return;
  const std::size_t n = tracks_.size() - first;
  rect_px_.resize(n);
  matches_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2f& p = tracks_[first + i].px;
    rect_px_[i] = rectifier_->rectify_left({p.x, p.y});
  }
  stages_.sm->match(rect_px_, matches_);
  for (std::size_t i = 0; i < n; ++i) tracks_[first + i].stereo = matches_[i];
}

void VisionFrontEnd::keyframe(const cv::Mat& left, const cv::Mat& right) {
  out_.keyframe = true;
  out_.R_ckf_c = R_ckf_c_;
  const Eigen::Matrix3d R_curr_kf = R_ckf_c_.transpose();
  const bool stereo = params_.keyframe.stereo;

  // Mono verification of the tracks that were there at the last keyframe.
  std::vector<std::size_t> index;
  std::vector<Eigen::Vector3d> a, b;
  if (params_.gv.mono) {
    // Tracks are only added at keyframes: every one was there at the last.
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      index.push_back(i);
      a.push_back(tracks_[i].f_kf);
      b.push_back(left_.bearing({tracks_[i].px.x, tracks_[i].px.y}));
    }
    out_.mono = stages_.gv->mono(a, b, R_curr_kf);
    if (out_.mono.status == RansacStatus::kOk)
      remove_flagged(index, out_.mono.inliers, out_.mono_removed);
  }

  // Stereo: rectify, triangulate, verify the 3D points.
  if (stereo) {
    stages_.ur->rectify(left, right, left_rect_, right_rect_);
    stages_.sm->set_pair(left_rect_, right.empty() ? cv::Mat() : right_rect_);
    triangulate(0, right);
    if (params_.gv.stereo) {
      index.clear();
      a.clear();
      b.clear();
      for (std::size_t i = 0; i < tracks_.size(); ++i) {
        if (!tracks_[i].has_p_kf || tracks_[i].stereo.status != StereoStatus::kValid) continue;
        index.push_back(i);
        a.push_back(tracks_[i].p_kf);
        b.push_back(tracks_[i].stereo.p_c0);
      }
      out_.stereo = stages_.gv->stereo(a, b, R_curr_kf);
      if (out_.stereo.status == RansacStatus::kOk)
        remove_flagged(index, out_.stereo.inliers, out_.stereo_removed);
    }
  } else {
    for (Track& t : tracks_) t.stereo = StereoPoint{};
  }

  // Age: one more keyframe; tracks past the limit end.
  std::size_t kept = 0;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    ++tracks_[i].age;
    if (tracks_[i].age > params_.keyframe.max_track_age) continue;
    tracks_[kept++] = tracks_[i];
  }
  out_.aged_out = static_cast<int>(tracks_.size() - kept);
  tracks_.resize(kept);

  // Top up from the candidate list (detected before FT or GV, see process).
  const int needed = params_.keyframe.max_features - static_cast<int>(tracks_.size());
  if (needed > 0 && out_.detect_status == DetectStatus::kOk) {
    prev_pts_.resize(tracks_.size());
    for (std::size_t i = 0; i < tracks_.size(); ++i) prev_pts_[i] = tracks_[i].px;
    const std::vector<cv::Point2f> fresh = stages_.fd->select(left, prev_pts_, needed);
    const std::size_t first = tracks_.size();
    for (const auto& p : fresh)
      tracks_.push_back({next_id_++, p, 1, Eigen::Vector3d::Zero(), false, Eigen::Vector3d::Zero(),
                         StereoPoint{}});
    if (stereo) triangulate(first, right);
    out_.detected = static_cast<int>(fresh.size());
  }

  // This keyframe becomes the reference of the next.
  for (Track& t : tracks_) {
    t.f_kf = left_.bearing({t.px.x, t.px.y});
    t.has_p_kf = stereo && t.stereo.status == StereoStatus::kValid;
    t.p_kf = t.stereo.p_c0;
  }
  R_ckf_c_.setIdentity();
  last_kf_ns_ = out_.timestamp_ns;
  ++keyframes_;
}

}  // namespace navion::golden::vfe
