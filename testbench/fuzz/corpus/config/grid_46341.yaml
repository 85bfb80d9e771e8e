fd:
  grid_cols: 46341
  grid_rows: 46341
  max_candidates: 2147483647
