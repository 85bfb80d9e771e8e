// Configuration of the golden VIO pipeline: one YAML file with the sections
// vio (this module), be (back end), imu (IMU front end), the vision front
// end's ft, fd, ur, sm, gv, keyframe, stages (implementation per stage),
// rest (stationarity) and zupt (the back end's zero-velocity updates). Every section and
// field is optional; the defaults are the chip's maximum configuration. config/vio.yaml lists the
// vio section; config/be.yaml, golden/ife/ife.yaml and config/vfe.yaml hold the others in the same
// format.
#pragma once

#include <concepts>
#include <ostream>
#include <string>
#include <type_traits>

#include "navion/golden/be/params.h"
#include "navion/golden/common/yaml_params.h"
#include "navion/golden/ife/params.h"
#include "navion/golden/vfe/params.h"

namespace navion::golden::vio {

struct VioParams {
  std::string init = "auto";  // auto | rest | motion: how the first state is found
  double rest_window =
      0.2;  // s of IMU before the first keyframe used for the rest check and gravity
  double rest_gyro_std = 0.02;   // at rest: gyro standard deviation per axis below this, rad/s
  double rest_accel_std = 0.15;  // at rest: accel standard deviation per axis below this, m/s^2
  int motion_keyframes =
      4;  // keyframe intervals of stereo motion for the initialization from motion
  double motion_velocity_sigma =
      0.1;  // prior velocity sigma after the initialization from motion, m/s
  bool imu_noise_from_dataset =
      true;                 // IMU noise densities and rate from the sequence's imu0/sensor.yaml
  int progress_every = 20;  // frames between progress callbacks
  int max_messages = 200;   // messages kept in the result (the rest are counted)

  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("init", s.init);
    v("rest_window", s.rest_window, Range{1e-3, 60, "s"});
    v("rest_gyro_std", s.rest_gyro_std, Range{1e-9, 10, "rad/s"});
    v("rest_accel_std", s.rest_accel_std, Range{1e-9, 100, "m/s^2"});
    v("motion_keyframes", s.motion_keyframes, Range{2, 200, "keyframes"});
    v("motion_velocity_sigma", s.motion_velocity_sigma, Range{1e-9, 100, "m/s"});
    v("imu_noise_from_dataset", s.imu_noise_from_dataset);
    v("progress_every", s.progress_every, Range{1, 1000000000, "frames"});
    v("max_messages", s.max_messages, Range{0, 1000000, ""});
  }
  void check(const YamlReader& r) const;
  bool operator==(const VioParams&) const = default;
};

// Stationarity while running (stationarity.h) and what the pipeline does at
// rest: the back end's zero-velocity updates (section zupt), the keyframe
// rule, mono's deferred vision. The IMU thresholds are vio.rest_window,
// rest_gyro_std and rest_accel_std. Host-side: the chip's control has no
// such registers yet.
struct RestParams {
  bool detect = true;  // detect rest at every frame; rest keyframes get zero-velocity updates
  double gravity_tolerance =
      0.5;  // at rest: mean specific force within this of gravity's magnitude, m/s^2
  double gyro_rate = 0.02;  // running: mean rate within this of the gyro bias estimate, rad/s
  double flow_px = 1.5;     // median displacement of the tracks over vio.rest_window below
                            // this, px (undistorted, at the left camera's focal length)
  int min_tracks = 10;      // fewer tracks common with that window's first frame: not at rest
  double keyframe_interval = 0.0;  // at rest the back end takes a keyframe at most this often, s
                                   // (others tracked only); 0 = every front-end keyframe
  double mono_parallax_px =
      8.0;  // mono from rest: vision enters the back end when the mean rotation-compensated
            // parallax of the tracks since the last frame at rest reaches this, px
  int mono_min_tracks = 20;  // ... over at least this many tracks

  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("detect", s.detect);
    v("gravity_tolerance", s.gravity_tolerance, Range{1e-6, 100, "m/s^2"});
    v("gyro_rate", s.gyro_rate, Range{1e-9, 10, "rad/s"});
    v("flow_px", s.flow_px, Range{0, 1e3, "px"});
    v("min_tracks", s.min_tracks, Range{1, 100000, "tracks"});
    v("keyframe_interval", s.keyframe_interval, Range{0, 3600, "s"});
    v("mono_parallax_px", s.mono_parallax_px, Range{0, 1e3, "px"});
    v("mono_min_tracks", s.mono_min_tracks, Range{1, 100000, "tracks"});
  }
  void check(const YamlReader&) const {}
  bool operator==(const RestParams&) const = default;
};

// Implementation of every pipeline stage: golden | csim | rtl | oracle. The
// VFE stages (ft, fd, ur, sm, gv and fc, the frame-buffer compression the
// kernels' FT, UR and SM read) and the IMU front end (ife) have golden, csim
// and rtl (testbench/stages); the back end (be) golden, csim and rtl. The
// oracles (testbench/oracle) replace a stage by the synthetic sequence's
// ground truth: ft (true projections), sm (true stereo depths), imu (the
// IMU samples without noise and bias; golden = the sequence's samples) and
// init (the true first state; golden = the initializer of vio.init). Which
// implementation is built into the program, and which stage has which, is
// checked where the stages are made (navion::stages::make_vfe_stages,
// make_pipeline_stages).
struct StageSelection {
  std::string ft = "golden";    // pyramid + feature tracking
  std::string fd = "golden";    // feature detection (candidate list + selection)
  std::string ur = "golden";    // undistort and rectify
  std::string sm = "golden";    // stereo matching
  std::string gv = "golden";    // geometric verification (RANSAC mono / stereo)
  std::string fc = "golden";    // frame-buffer compression read by csim/rtl ft, ur, sm
  std::string ife = "golden";   // IMU preintegration
  std::string be = "golden";    // back end
  std::string imu = "golden";   // the IMU samples: the sequence's (golden) or oracle
  std::string init = "golden";  // the first state: the initializer (golden) or oracle

  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("ft", s.ft);
    v("fd", s.fd);
    v("ur", s.ur);
    v("sm", s.sm);
    v("gv", s.gv);
    v("fc", s.fc);
    v("ife", s.ife);
    v("be", s.be);
    v("imu", s.imu);
    v("init", s.init);
  }
  void check(const YamlReader& r) const;
  bool operator==(const StageSelection&) const = default;

  static constexpr const char* kVfeStages[] = {"ft", "fd", "ur", "sm", "gv", "fc"};
  static bool valid_implementation(const std::string& v) {
    return v == "golden" || v == "csim" || v == "rtl" || v == "oracle";
  }
  // One stage by name; a std::invalid_argument naming the stage (and the
  // stages there are) or the value (and the values allowed).
  void set(const std::string& stage, const std::string& implementation);
  const std::string& get(const std::string& stage) const;
  // "ft=csim" as on the command line.
  void set_from_assignment(const std::string& assignment);
  // Every VFE stage (ft fd ur sm gv fc) at once: `navion run --vfe csim`.
  void set_vfe(const std::string& implementation);
};

struct VioConfig {
  VioParams vio;
  be::BeParams be;
  ife::ImuParams imu;
  vfe::VfeParams vfe;  // vfe.keyframe.stereo selects stereo or mono mode
  StageSelection stages;
  RestParams rest;
  be::ZuptParams zupt;
  bool stereo() const { return vfe.keyframe.stereo; }
  bool operator==(const VioConfig&) const = default;
};

// Calls f(name, section) for each section of a configuration file, in file
// order: the one list the loader, the reference and the sweep's grid read.
template <class Config, class F>
  requires std::same_as<std::remove_const_t<Config>, VioConfig>
void for_each_section(Config& c, F&& f) {
  f("vio", c.vio);
  f("be", c.be);
  f("imu", c.imu);
  f("ft", c.vfe.ft);
  f("fd", c.vfe.fd);
  f("ur", c.vfe.ur);
  f("sm", c.vfe.sm);
  f("gv", c.vfe.gv);
  f("keyframe", c.vfe.keyframe);
  f("stages", c.stages);
  f("rest", c.rest);
  f("zupt", c.zupt);
}

// Loads a configuration file (see above). A bad field or an unknown key is a
// ParamError naming the file, the field and the line.
VioConfig load_vio_config(const std::string& path);

std::ostream& operator<<(std::ostream& os, const VioParams& p);
std::ostream& operator<<(std::ostream& os, const StageSelection& s);
std::ostream& operator<<(std::ostream& os, const VioConfig& c);

}  // namespace navion::golden::vio
