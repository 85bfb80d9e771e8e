fd:
  grid_cols: 65536
  grid_rows: 65536
