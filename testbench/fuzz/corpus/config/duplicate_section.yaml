be:
  horizon: 3
ft: {}
be:
  iterations: 2
