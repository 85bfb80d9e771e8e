// A pointer walk whose exit value indvars rewrites as an i8 GEP with offset
// zext(((e << 2) & 252) + 4): the offset's two low bits are known zero.
unsigned g[64];

unsigned walk(unsigned e, unsigned v) {
  unsigned* p = g;
  e &= 63;
  while (e-- > 0) p++;
  *p = v;
  return g[v & 63];
}
