// One of two arrays read (global RAMs, a select of two loads on chip), one
// of two parameters read (a branch: only the chosen port is read), a store
// through a choice of local arrays, a write-only global.
int ga[8];
int gb[8];
int trace[8];  // only written: no RAM

int choice(const int* pa, const int* pb, int c, int i) {
  int loc_a[8] = {0}, loc_b[8] = {0};
  ga[i & 7] = i;
  gb[(i + 1) & 7] = c;
  trace[i & 7] = c + i;
  int r;
  if (c)
    r = ga[i & 7];
  else
    r = gb[i & 7];
  int p = c > 1 ? pa[i] : pb[i];
  int* d = (c & 2) ? &loc_a[i & 7] : &loc_b[i & 7];
  *d = r;
  return r + p + loc_a[c & 7] - loc_b[c & 7];
}
