# Back end parameters (golden/be): the fixed-lag smoother. These values are the
# chip's maximum configuration (horizon 20 keyframes, feature age 10, one
# Gauss-Newton iteration per keyframe) and equal the in-class defaults of
# golden/be/include/navion/golden/be/params.h. Every field is optional.

be:
  horizon: 20                  # keyframes in the window (H is 300 x 300)
  iterations: 1                # Gauss-Newton iterations per keyframe
  step_tolerance: 1.0e-6       # stop iterating below this |dx|
  max_track_age: 10            # newest observations a landmark uses
  # vision measurement model
  pixel_sigma: 0.2             # pixels (tuned on the synthetic presets; see docs/golden_be.md)
  huber_pixels: 1.0            # robust threshold, pixels; 0 = off
  outlier_pixels: 6.0          # a landmark with an observation this far off is dropped
  min_depth: 0.1               # m
  max_depth: 40.0              # m
  min_parallax_deg: 1.0        # mono triangulation
  triangulation_iterations: 3  # Gauss-Newton steps on each landmark
  landmark_condition: 1.0e-6   # smallest / largest eigenvalue of the landmark information
  stereo_right_rows: true      # use the right image coordinate
  # prior on the first keyframe
  prior_roll_pitch_sigma: 0.02   # rad
  prior_yaw_sigma: 1.0e-4        # rad
  prior_position_sigma: 1.0e-4   # m
  prior_velocity_sigma: 0.05     # m/s
  prior_gyro_bias_sigma: 5.0e-3  # rad/s
  prior_accel_bias_sigma: 0.1    # m/s^2
  # numerical safeguards
  pivot_floor: 1.0e-12         # relative Cholesky pivot floor
  condition_limit: 1.0e14      # largest / smallest pivot
  damping_initial: 1.0e-6      # first Levenberg damping, relative to diag(H)
  damping_factor: 100.0        # damping growth per retry
  damping_retries: 4           # then the window is reset
  max_step_rotation: 0.5       # rad
  max_step_position: 5.0       # m
