# Golden VIO pipeline parameters (golden/vio). The file given to
# `navion run --config FILE` may hold the sections vio (below), be
# (config/be.yaml), imu (golden/ife/ife.yaml) and the vision front end's
# ft, fd, ur, sm, gv, keyframe (config/vfe.yaml) and stages (below); every section and field is
# optional and the defaults are the chip's maximum configuration. These values
# equal the in-class defaults of golden/vio/include/navion/golden/vio/config.h.

vio:
  init: auto                   # auto | rest | motion
  rest_window: 0.2             # s of IMU before a keyframe for the rest check and gravity
  rest_gyro_std: 0.02          # rad/s per axis, at most, at rest
  rest_accel_std: 0.15         # m/s^2 per axis, at most, at rest
  motion_keyframes: 4          # keyframe intervals of stereo motion for the initialization from motion
  motion_velocity_sigma: 0.1   # m/s, prior after the initialization from motion
  imu_noise_from_dataset: true # noise densities and rate from imu0/sensor.yaml
  progress_every: 20           # frames between progress reports
  max_messages: 200            # messages kept in the result

# Implementation of every stage: golden (floating point), csim (the fixed-point
# kernels compiled natively) or rtl (their Verilated RTL; see
# docs/kernels/vfe_stages.md). `navion run --vfe X` sets ft fd ur sm gv fc,
# `--stage ft=csim` one stage; both override this section.
stages:
  ft: golden                   # pyramid + feature tracking
  fd: golden                   # feature detection (candidate list + selection)
  ur: golden                   # undistort and rectify
  sm: golden                   # stereo matching
  gv: golden                   # RANSAC, mono 2-point and stereo 1-point
  fc: golden                   # frame-buffer compression read by csim/rtl ur and sm
  ife: golden                  # IMU preintegration: golden | csim | rtl (docs/kernels/be_stages.md)
  be: golden                   # back end: golden | csim (the BE tops have no RTL yet)
