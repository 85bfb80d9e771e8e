# Vision front end parameters (golden/vfe). These values are the chip's
# maximum configuration (Navion, Table III) and the public software parameter
# set that matches it; they equal the in-class defaults of
# golden/vfe/include/navion/golden/vfe/params.h. Every field is optional.

ft:                      # pyramidal Lucas-Kanade tracking
  levels: 3              # pyramid levels (max level 2)
  window: 15             # window side, pixels
  max_iterations: 30     # per level
  epsilon: 0.1           # stop when the step is at most this, pixels
  min_eigen: 1.0e-4      # least eigenvalue of G per window pixel
  gyro_prediction: true  # initial positions from the gyro rotation
  max_residual: 20.0     # mean |template - match| that loses a track, grey; 0 = off

fd:                      # Shi-Tomasi detection on a grid
  grid_cols: 7
  grid_rows: 5
  max_candidates: 1824   # candidate list per frame
  block_size: 3          # structure-tensor window
  quality_level: 0.001   # relative to the best score of the frame
  min_score: 1.0e-6      # absolute floor of the score
  min_distance: 10.0     # pixels to every existing feature
  border: 8              # pixels kept free at the image edge
  subpixel: true
  subpixel_half_window: 5
  subpixel_iterations: 40
  subpixel_epsilon: 0.001

ur:                      # undistort and rectify
  zero_disparity: true   # common principal point
  focal: 0.0             # 0 = mean fv of the two cameras
  alpha: -1.0            # stereoRectify scaling: < 0 none, 0 valid pixels only, 1 all pixels
  undistort_iterations: 20

sm:                      # stereo template matching
  template_cols: 51
  template_rows: 5
  search_cols: 421
  search_rows: 5
  min_depth: 0.1         # metres
  max_depth: 15.0        # metres
  subpixel: true
  max_mean_ssd: 900.0    # grey^2 per template pixel
  min_template_std: 2.0  # grey levels

gv:                      # geometric verification (gyro-informed RANSAC)
  mono: true             # 2-point
  stereo: true           # 1-point
  max_iterations: 100
  probability: 0.995
  mono_threshold: 1.4e-3  # radians
  stereo_threshold: 1.0   # metres
  min_inliers_mono: 10
  min_inliers_stereo: 5
  seed: 12345

keyframe:
  stereo: true           # false: mono mode
  interval: 0.2          # seconds
  min_tracked: 50        # fewer tracked features forces a keyframe
  max_features: 200
  max_track_age: 10      # keyframes
