be:
  horizon: 3
  horizon: 4
