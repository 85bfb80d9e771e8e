#include "read_cursor.h"

namespace {
uint8_t buf[64];
const uint8_t* cursor = buf;

uint32_t next_byte() { return *cursor++; }

// A little-endian 16-bit value read through the cursor.
uint32_t next_u16() {
  const uint32_t lo = next_byte();
  return lo | next_byte() << 8;
}
}  // namespace

uint32_t read_cursor(const uint8_t* in, uint32_t n) {
  n &= 63;
  for (uint32_t i = 0; i < 64; ++i) buf[i] = i < n ? in[i] : uint8_t(i);
  cursor = buf + 1;
  uint32_t h = next_byte();
  while (cursor < buf + 61) h = h * 31 + next_u16();
  return h ^ uint32_t(cursor - buf);
}
