// Bit-pattern comparison of C-sim and RTL outputs for the BE co-simulation
// tests: doubles by their binary64 bits (so NaN payloads and signed zeros
// count), integers exactly; the first few differences are printed.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>

namespace navion::test {

inline std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Number of doubles of c and r (n each) whose bit patterns differ.
inline int diff_doubles(const char* name, const double* c, const double* r, int n) {
  int bad = 0;
  for (int k = 0; k < n; ++k) {
    if (bits(c[k]) == bits(r[k])) continue;
    if (++bad <= 4) {
      std::printf("  %s[%d]: csim %.17g (0x%016llx) rtl %.17g (0x%016llx)\n", name, k, c[k],
                  static_cast<unsigned long long>(bits(c[k])), r[k],
                  static_cast<unsigned long long>(bits(r[k])));
    }
  }
  return bad;
}

inline int diff_ints(const char* name, const int* c, const int* r, int n) {
  int bad = 0;
  for (int k = 0; k < n; ++k) {
    if (c[k] == r[k]) continue;
    if (++bad <= 4) std::printf("  %s[%d]: csim %d rtl %d\n", name, k, c[k], r[k]);
  }
  return bad;
}

// Fills n doubles with a quiet NaN carrying the payload tag, so a word a
// side leaves unwritten stays recognizable.
inline void fill_nan(double* p, int n, std::uint64_t tag) {
  const std::uint64_t b = 0x7ff8000000000000ull | (tag & 0x0007ffffffffffffull);
  for (int k = 0; k < n; ++k) std::memcpy(&p[k], &b, sizeof b);
}

}  // namespace navion::test
