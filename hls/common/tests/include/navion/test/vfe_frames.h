// Rendered stereo frames for the VFE kernel tests: short navion_synth
// sequences (textured room, boxes, motion blur, noise) with their cameras
// and poses, so kernels can be run next to the golden front end.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "navion/golden/common/camera.h"
#include "navion/synth/generator.h"

namespace navion::test {

inline golden::PinholeRadtan camera_of(const CameraCalibration& c) {
  golden::PinholeRadtan cam;
  cam.width = c.width;
  cam.height = c.height;
  cam.fu = c.intrinsics[0];
  cam.fv = c.intrinsics[1];
  cam.cu = c.intrinsics[2];
  cam.cv = c.intrinsics[3];
  cam.k1 = c.distortion[0];
  cam.k2 = c.distortion[1];
  cam.p1 = c.distortion[2];
  cam.p2 = c.distortion[3];
  cam.T_b_c.matrix() = c.T_B_S;
  return cam;
}

struct RenderedSequence {
  golden::PinholeRadtan cam0, cam1;
  std::vector<cv::Mat> left, right;       // 8-bit grey, 752 x 480
  std::vector<Eigen::Isometry3d> T_w_c0;  // left camera pose per frame
};

// `frames` consecutive frames starting at frame `first` of a preset.
inline RenderedSequence render_sequence(const std::string& preset, int first, int frames,
                                        std::uint64_t seed = 3) {
  synth::GeneratorOptions opt;
  opt.preset = preset;
  opt.duration_s = (first + frames + 1) / 20.0;
  opt.seed = seed;
  synth::Generator gen(opt);
  RenderedSequence s;
  s.cam0 = camera_of(gen.calibration().cameras[0]);
  s.cam1 = camera_of(gen.calibration().cameras[1]);
  const double rate = gen.calibration().cameras[0].rate_hz;
  for (int k = first; k < first + frames; ++k) {
    const double t = k / rate;
    auto [l, r] = gen.render_stereo(t, static_cast<std::uint64_t>(k));
    s.left.push_back(l.clone());
    s.right.push_back(r.clone());
    s.T_w_c0.push_back(gen.T_w_c(0, t));
  }
  return s;
}

}  // namespace navion::test
