ft:
  epsilon: .nan
sm:
  max_depth: .inf
