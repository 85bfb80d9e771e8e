#include "crc.h"

static uint32_t crc32_of(const uint8_t* p, int32_t n) {
  uint32_t c = 0xffffffffu;
  for (int32_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int b = 0; b < 8; ++b) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}

static uint32_t crc16_of(const uint8_t* p, int32_t n) {
  uint32_t c = 0xffff;
  for (int32_t i = 0; i < n; ++i) {
    c ^= (uint32_t)p[i] << 8;
    for (int b = 0; b < 8; ++b) c = ((c << 1) ^ ((c & 0x8000u) ? 0x1021u : 0u)) & 0xffffu;
  }
  return c;
}

int32_t crc(const uint8_t* data, int32_t n, uint32_t* crc32, uint32_t* crc16) {
  static const uint8_t check[9] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  const int32_t bad = crc32_of(check, 9) != 0xcbf43926u || crc16_of(check, 9) != 0x29b1u;
  *crc32 = crc32_of(data, n);
  *crc16 = crc16_of(data, n);
  return bad;
}
