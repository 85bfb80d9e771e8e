keyframe:
  interval: 1e300
vio:
  rest_window: 1e300
