keyframe:
  max_features: 2147483647
