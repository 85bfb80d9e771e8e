#include "div_const.h"

namespace {
uint64_t fold(uint64_t h, uint64_t v) { return (h << 7 | h >> 57) ^ v; }
}  // namespace

uint64_t div_const(int32_t sa, uint32_t ub, int64_t sc, uint64_t ud, int16_t se, uint8_t uf) {
  uint64_t h = 0;
  h = fold(h, uint32_t(sa / 3));
  h = fold(h, uint32_t(sa % 3));
  h = fold(h, uint32_t(sa / -7));
  h = fold(h, uint32_t(sa % -7));
  h = fold(h, uint32_t(sa / 1000));
  h = fold(h, uint32_t(sa % 20));
  h = fold(h, uint32_t(sa / 0x7fffffff));
  h = fold(h, ub / 10u);
  h = fold(h, ub % 10u);
  h = fold(h, ub / 641u);
  h = fold(h, ub % 0xfffffffbu);
  h = fold(h, ub / 0x80000001u);
  h = fold(h, uint64_t(sc / 65537));
  h = fold(h, uint64_t(sc % 1000000007));
  h = fold(h, uint64_t(sc / -3));
  h = fold(h, ud / 10u);
  h = fold(h, ud % 65537u);
  h = fold(h, ud / 0xffffffffffffffc5u);
  h = fold(h, uint64_t(int64_t(se / 5)));
  h = fold(h, uint64_t(int64_t(se % 5)));
  h = fold(h, uint64_t(uf / 3u));
  h = fold(h, uint64_t(uf % 255u));
  h = fold(h, uint64_t(uint32_t(ub & 0xffff) * 3u % 7u));  // an operand with known leading zeros
  return h;
}
