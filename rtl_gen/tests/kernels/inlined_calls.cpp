#include "inlined_calls.h"

namespace {
template <int SHIFT>
uint32_t mix(uint32_t x) {
  return (x ^ (x >> SHIFT)) * 0x45d9f3bu;
}

uint32_t clampu(uint32_t x, uint32_t hi) { return x > hi ? hi : x; }

uint32_t step(uint32_t acc, uint32_t v) { return mix<16>(acc + clampu(v, 1u << 30)) ^ mix<7>(v); }

uint32_t reduce(const uint32_t* v, int n) {
  uint32_t acc = 0;
  for (int i = 0; i < n; ++i) acc = step(acc, v[i]);
  return acc;
}
}  // namespace

uint32_t inlined_calls(const uint32_t* v, int n) { return reduce(v, n) + reduce(v, n / 2); }
