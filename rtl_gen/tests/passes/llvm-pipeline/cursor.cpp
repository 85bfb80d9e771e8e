// A static pointer variable used as a read cursor into one array, and one
// that may point into either of two arrays.
static unsigned buf[16];
static unsigned other[16];
static unsigned* cursor = buf;
static unsigned* either = buf;

unsigned cursor_sum(unsigned n) {
  for (int i = 0; i < 16; ++i) buf[i] = i * 3u;
  cursor = buf + 1;
  unsigned s = 0;
  for (unsigned i = 0; i < (n & 7); ++i) s += *cursor++;
  return s;
}

unsigned two_arrays(unsigned n) {
  for (int i = 0; i < 16; ++i) other[i] = buf[i] = i;
  if (n & 1) either = other;
  return *either;
}
