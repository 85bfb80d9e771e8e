ft:
  max_iterations: 2000000000
fd:
  subpixel_iterations: 2000000000
gv:
  max_iterations: 2000000000
