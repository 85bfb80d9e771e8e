// Three nested loops whose trip counts are only bounded by their 32-bit
// counters: the maximum cycle count exceeds 64 bits.
unsigned unbounded(unsigned a, unsigned b, unsigned c) {
  unsigned s = 0;
  for (unsigned i = a; i-- > 0;)
    for (unsigned j = b ^ i; j-- > 0;)
      for (unsigned k = c ^ j; k-- > 0;) s = s * 3 + k;
  return s;
}
