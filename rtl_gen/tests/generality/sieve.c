#include "sieve.h"

static uint8_t composite[512];

static int32_t run(int32_t limit, int32_t* digits) {
  int32_t n = 0, d = 0;
  for (int32_t i = 0; i < 512; ++i) composite[i] = i < 2;
  for (int32_t i = 2; i * i < limit; ++i)
    if (!composite[i])
      for (int32_t j = i * i; j < limit; j += i) composite[j] = 1;
  for (int32_t i = 2; i < limit; ++i) {
    if (composite[i]) continue;
    ++n;
    for (int32_t v = i; v > 0; v /= 10) d += v % 10; /* division by a constant */
  }
  *digits = d;
  return n;
}

int32_t sieve(int32_t limit, int32_t* count, int32_t* digits) {
  int32_t unused = 0;
  const int32_t bad = run(512, &unused) != 97;
  if (limit < 0) limit = 0;
  if (limit > 512) limit = 512;
  *count = run(limit, digits);
  return bad;
}
