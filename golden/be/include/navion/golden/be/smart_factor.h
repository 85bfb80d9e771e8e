// The structureless vision factor shared by the stereo and mono variants
// (smart factors, as GTSAM's SmartProjectionFactor): a landmark seen from
// several keyframes is triangulated at the current poses, every observation
// is linearized in the keyframe pose [dtheta, dp] and in the landmark
// position, and the landmark is eliminated by the Schur complement
//   H = F^T F - F^T E (E^T E)^-1 E^T F,   e = -(F^T r - F^T E (E^T E)^-1 E^T r)
// (equivalent to projecting onto the null space of E). What remains is a
// dense 6n x 6n block over the n observing keyframes.
//
// Measurement model: a pinhole of focal f and principal point (cx, cy) at
// T_c_b in the body frame, and optionally a right camera displaced by the
// baseline along the camera's x axis (a rectified stereo pair):
//   u_l = f X / Z + cx,   v = f Y / Z + cy,   u_r = f (X - b) / Z + cx_right
// with (X, Y, Z) = R_c_b R_w_b^T (p_w - p_w_b) + t_c_b. Residuals are in
// pixels, whitened by pixel_sigma, with a Huber weight per observation.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "navion/golden/be/params.h"
#include "navion/golden/be/state.h"

namespace navion::golden::be {

using Mat36 = Eigen::Matrix<double, 3, 6>;

struct VisionCamera {
  Mat3 R_c_b = Mat3::Identity();  // body -> camera rotation
  Vec3 t_c_b = Vec3::Zero();      // body origin in the camera frame
  double f = 1.0;                 // focal length, pixels
  double cx = 0, cy = 0;          // principal point, pixels
  double cx_right = 0;            // right camera's principal point x, pixels
  double baseline = 0;            // m; 0 for a single camera
};

// One observation of a landmark from the keyframe in window slot `slot`:
// z = (u_l, v, u_r) pixels; u_r is used only when has_right.
struct VisionMeasurement {
  int slot = 0;
  Vec3 z = Vec3::Zero();
  bool has_right = false;
};

enum class LandmarkStatus : std::uint8_t {
  kValid,
  kTooFewObservations,  // fewer than two keyframes
  kDegenerate,          // the landmark is not determined (no parallax, singular 3x3 information)
  kBehindCamera,        // nearer than min_depth to an observing camera (or behind it)
  kTooFar,              // farther than max_depth
  kOutlier,             // an observation is more than outlier_pixels off after triangulation
};
const char* to_string(LandmarkStatus s);
inline constexpr int kLandmarkStatusCount = 6;

struct LandmarkLinearization {
  LandmarkStatus status = LandmarkStatus::kTooFewObservations;
  Vec3 p_w = Vec3::Zero();  // triangulated landmark
  std::vector<int> slots;   // the observing keyframes, in observation order
  Eigen::MatrixXd H;        // 6n x 6n information on [dtheta, dp] of the slots, landmark eliminated
  Eigen::VectorXd e;        // 6n
  double cost = 0;          // 0.5 sum rho(|r|^2) at the eliminated optimum
  double max_error_px = 0;  // largest observation error after triangulation
};

class SmartVisionFactor {
 public:
  SmartVisionFactor(const VisionCamera& camera, const BeParams& params)
      : cam_(camera), params_(params) {}

  // Point in the camera frame of keyframe x.
  Vec3 to_camera(const KeyframeState& x, const Vec3& p_w) const;
  // Unwhitened residual (predicted - measured), pixels; third row 0 without a right image.
  Vec3 residual(const KeyframeState& x, const Vec3& p_w, const VisionMeasurement& m) const;
  // Residual with its Jacobians in [dtheta, dp] of x (F) and in p_w (E).
  Vec3 linearize_observation(const KeyframeState& x, const Vec3& p_w, const VisionMeasurement& m,
                             Mat36& F, Mat3& E) const;

  // Gauss-Newton on the landmark alone (poses fixed) from p_w; returns false
  // if its 3x3 information is singular.
  bool refine(const std::vector<const KeyframeState*>& states,
              const std::vector<VisionMeasurement>& obs, Vec3& p_w) const;

  // Triangulates from p_init, checks the landmark, and eliminates it.
  // states[k] is the keyframe of obs[k].
  LandmarkLinearization linearize(const std::vector<const KeyframeState*>& states,
                                  const std::vector<VisionMeasurement>& obs,
                                  const Vec3& p_init) const;

  const VisionCamera& camera() const { return cam_; }
  const BeParams& params() const { return params_; }

 private:
  VisionCamera cam_;
  BeParams params_;
};

}  // namespace navion::golden::be
