#include "pointer_walk_exit.h"

namespace {
uint32_t g[64];
}  // namespace

uint32_t pointer_walk_exit(uint32_t e, uint32_t v) {
  for (int i = 0; i < 64; ++i) g[i] = uint32_t(i) * 0x9e3779b9u;
  uint32_t* p = g;
  e &= 63;
  while (e-- > 0) p++;
  *p = v;
  uint32_t s = 0;
  for (int i = 0; i < 64; ++i) s = (s << 1 | s >> 31) ^ g[i];
  return s;
}
