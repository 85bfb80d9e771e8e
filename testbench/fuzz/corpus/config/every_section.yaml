vio:
  init: motion
be:
  horizon: 10
imu:
  gravity: 9.8
ft:
  levels: 2
fd:
  grid_cols: 4
ur:
  alpha: 0
sm:
  template_cols: 31
gv:
  seed: 7
keyframe:
  stereo: false
stages:
  ft: csim
