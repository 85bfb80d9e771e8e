// Parameters of the vision front end, one struct per module. The in-class
// defaults are the chip's maximum configuration (Navion, Table III) and the
// public software parameter set that matches it; config/vfe.yaml repeats them.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "navion/golden/common/yaml_params.h"

namespace navion::golden::vfe {

// FT: pyramidal Lucas-Kanade tracking.
struct FtParams {
  int levels = 3;           // pyramid levels, level 0 is full resolution (max level 2)
  int window = 15;          // square window side in pixels, odd
  int max_iterations = 30;  // Gauss-Newton iterations per level
  double epsilon = 0.1;     // stop when the step is at most this long, pixels
  double min_eigen = 1e-4;  // least eigenvalue of the gradient matrix per window pixel, (grey/px)^2
  bool gyro_prediction = true;  // start from the position predicted by the gyro rotation
  double max_residual =
      20.0;  // mean |template - match| at level 0 above this loses the track, grey; 0 = off

  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("levels", s.levels, Range{1, 6, ""});
    v("window", s.window, Range{3, 31, "px"});
    v("max_iterations", s.max_iterations, Range{1, 1000, ""});
    v("epsilon", s.epsilon, Range{0, 100, "px"});
    v("min_eigen", s.min_eigen, Range{0, 1e6, "(grey/px)^2"});
    v("gyro_prediction", s.gyro_prediction);
    v("max_residual", s.max_residual, Range{0, 255, "grey"});
  }
  void check(const YamlReader& r) const;
  bool operator==(const FtParams&) const = default;
};

// FD: Shi-Tomasi corners on a grid.
struct FdParams {
  int grid_cols = 7;                // grid cells across the image
  int grid_rows = 5;                // grid cells down the image
  int max_candidates = 1824;        // candidate list length per frame (shared evenly by the cells)
  int block_size = 3;               // structure-tensor window side, pixels (Sobel 3x3 gradients)
  double quality_level = 0.001;     // candidates score at least this fraction of the best score
  double min_score = 1e-6;          // and at least this absolute score (a flat frame has none)
  double min_distance = 10.0;       // new features keep this distance to every feature, pixels
  int border = 8;                   // no candidate closer than this to the image edge, pixels
  bool subpixel = true;             // refine selected corners to subpixel accuracy
  int subpixel_half_window = 5;     // refinement window is 2*half+1 pixels square
  int subpixel_iterations = 40;     // refinement iterations
  double subpixel_epsilon = 0.001;  // refinement stops when the step is below this, pixels

  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("grid_cols", s.grid_cols, Range{1, 64, ""});
    v("grid_rows", s.grid_rows, Range{1, 64, ""});
    v("max_candidates", s.max_candidates, Range{1, 100000, ""});
    v("block_size", s.block_size, Range{2, 15, "px"});
    v("quality_level", s.quality_level, Range{0, 1, ""});
    v("min_score", s.min_score, Range{0, 1e12, "grey^4"});
    v("min_distance", s.min_distance, Range{0, 10000, "px"});
    v("border", s.border, Range{2, 10000, "px"});
    v("subpixel", s.subpixel);
    v("subpixel_half_window", s.subpixel_half_window, Range{1, 15, "px"});
    v("subpixel_iterations", s.subpixel_iterations, Range{1, 1000, ""});
    v("subpixel_epsilon", s.subpixel_epsilon, Range{0, 10, "px"});
  }
  void check(const YamlReader& r) const;
  bool operator==(const FdParams&) const = default;
};

// UR: undistortion and stereo rectification.
struct UrParams {
  bool zero_disparity =
      true;            // same principal point in both rectified images (CALIB_ZERO_DISPARITY)
  double focal = 0.0;  // rectified focal length in pixels; 0 takes the mean fv, as stereoRectify
  double alpha =
      -1.0;  // < 0: no scaling; 0..1 scales f as stereoRectify (0 valid pixels only, 1 all pixels)
  int undistort_iterations = 20;  // Gauss-Newton steps when undistorting a point
  bool binary32 = false;  // round the rectification to binary32, as the chip's RECT registers

  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("zero_disparity", s.zero_disparity);
    v("focal", s.focal, Range{0, 1e6, "px"});
    v("alpha", s.alpha, Range{-1, 1, ""});
    v("undistort_iterations", s.undistort_iterations, Range{1, 1000, ""});
    v("binary32", s.binary32);
  }
  void check(const YamlReader& r) const;
  bool operator==(const UrParams&) const = default;
};

// SM: stereo template matching along the rectified horizontal line.
struct SmParams {
  int template_cols = 51;       // template width, pixels, odd
  int template_rows = 5;        // template height, pixels, odd
  int search_cols = 421;        // search region width, pixels (disparities 0 .. search - template)
  int search_rows = 5;          // search region height, pixels (>= template_rows)
  double min_depth = 0.1;       // nearest accepted point, metres
  double max_depth = 15.0;      // farthest accepted point, metres
  bool subpixel = true;         // parabola fit of the SSD around its minimum
  double max_mean_ssd = 900.0;  // best SSD per template pixel must stay below this, grey^2
  double min_template_std = 2.0;  // template standard deviation below this is textureless, grey

  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("template_cols", s.template_cols, Range{3, 255, "px"});
    v("template_rows", s.template_rows, Range{1, 255, "px"});
    v("search_cols", s.search_cols, Range{4, 4096, "px"});
    v("search_rows", s.search_rows, Range{1, 255, "px"});
    v("min_depth", s.min_depth, Range{1e-3, 1e4, "m"});
    v("max_depth", s.max_depth, Range{1e-3, 1e6, "m"});
    v("subpixel", s.subpixel);
    v("max_mean_ssd", s.max_mean_ssd, Range{1e-9, 65025, "grey^2"});
    v("min_template_std", s.min_template_std, Range{0, 255, "grey"});
  }
  void check(const YamlReader& r) const;
  bool operator==(const SmParams&) const = default;
};

// GV: gyro-informed RANSAC.
struct GvParams {
  bool mono = true;                // 2-point RANSAC on the tracks between keyframes
  bool stereo = true;              // 1-point RANSAC on the stereo points between keyframes
  int max_iterations = 100;        // RANSAC iterations at most
  double probability = 0.995;      // confidence of drawing one outlier-free sample
  double mono_threshold = 1.4e-3;  // bearing to epipolar plane, radians (1 - cos = 1e-6)
  double stereo_threshold = 1.0;   // 3D point distance after the motion, metres
  int min_inliers_mono = 10;       // fewer mono inliers is a failed verification
  int min_inliers_stereo = 5;      // fewer stereo inliers is a failed verification
  std::uint32_t seed = 12345;      // random-number seed, for repeatable runs

  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("mono", s.mono);
    v("stereo", s.stereo);
    v("max_iterations", s.max_iterations, Range{1, 100000, ""});
    v("probability", s.probability, Range{0, 1, ""});
    v("mono_threshold", s.mono_threshold, Range{1e-9, 3.2, "rad"});
    v("stereo_threshold", s.stereo_threshold, Range{1e-9, 1e3, "m"});
    v("min_inliers_mono", s.min_inliers_mono, Range{2, 100000, ""});
    v("min_inliers_stereo", s.min_inliers_stereo, Range{1, 100000, ""});
    v("seed", s.seed, Range{0, 4294967295, ""});
  }
  void check(const YamlReader& r) const;
  bool operator==(const GvParams&) const = default;
};

// Keyframe selection and feature-track management.
struct KeyframeParams {
  bool stereo = true;      // stereo mode (SM and stereo RANSAC); false is mono
  double interval = 0.2;   // a keyframe at least this often, seconds
  int min_tracked = 50;    // fewer tracked features forces a keyframe
  int max_features = 200;  // features tracked per frame
  int max_track_age = 10;  // a track ends after this many keyframes

  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("stereo", s.stereo);
    v("interval", s.interval, Range{1e-3, 3600, "s"});
    v("min_tracked", s.min_tracked, Range{0, 100000, ""});
    v("max_features", s.max_features, Range{1, 100000, ""});
    v("max_track_age", s.max_track_age, Range{1, 1000, "keyframes"});
  }
  void check(const YamlReader& r) const;
  bool operator==(const KeyframeParams&) const = default;
};

struct VfeParams {
  FtParams ft;
  FdParams fd;
  UrParams ur;
  SmParams sm;
  GvParams gv;
  KeyframeParams keyframe;
  bool operator==(const VfeParams&) const = default;
};

// Loads a VFE parameter file with sections ft, fd, ur, sm, gv, keyframe; each
// section and each field is optional (defaults kept). A bad field or an
// unknown key is a ParamError naming the file, the field and the line.
VfeParams load_vfe_params(const std::string& path);

std::ostream& operator<<(std::ostream& os, const FtParams& p);
std::ostream& operator<<(std::ostream& os, const FdParams& p);
std::ostream& operator<<(std::ostream& os, const UrParams& p);
std::ostream& operator<<(std::ostream& os, const SmParams& p);
std::ostream& operator<<(std::ostream& os, const GvParams& p);
std::ostream& operator<<(std::ostream& os, const KeyframeParams& p);
std::ostream& operator<<(std::ostream& os, const VfeParams& p);

}  // namespace navion::golden::vfe
