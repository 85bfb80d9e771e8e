ft: &a
  levels: 2
fd: *a
