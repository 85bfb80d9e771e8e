ft:
  window: 14
sm:
  template_cols: 50
  search_rows: 6
