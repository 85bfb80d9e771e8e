#include "g711.h"

static uint8_t mu_encode(int32_t x) {
  const int32_t bias = 0x84;
  int32_t sign = 0;
  if (x < 0) {
    x = -x;
    sign = 0x80;
  }
  if (x > 32635) x = 32635;
  x += bias;
  int32_t exp = 7;
  for (int32_t mask = 0x4000; exp > 0 && !(x & mask); mask >>= 1) --exp;
  const int32_t mant = (x >> (exp + 3)) & 0x0f;
  return (uint8_t)~(sign | exp << 4 | mant);
}

static int32_t mu_decode(uint8_t code) {
  const int32_t c = ~code & 0xff;
  const int32_t exp = (c >> 4) & 7;
  const int32_t x = ((((c & 0x0f) << 3) + 0x84) << exp) - 0x84;
  return (c & 0x80) ? -x : x;
}

static uint8_t a_encode(int32_t x) {
  int32_t sign = 0x80;
  if (x < 0) {
    x = -x - 1;
    sign = 0;
  }
  if (x > 32767) x = 32767;
  int32_t exp = 7;
  for (int32_t mask = 0x4000; exp > 0 && !(x & mask); mask >>= 1) --exp;
  const int32_t mant = exp ? (x >> (exp + 3)) & 0x0f : (x >> 4) & 0x0f;
  return (uint8_t)((sign | exp << 4 | mant) ^ 0x55);
}

static int32_t a_decode(uint8_t code) {
  const int32_t c = code ^ 0x55;
  const int32_t exp = (c >> 4) & 7;
  int32_t x = (c & 0x0f) << 4;
  x = exp ? (x + 0x108) << (exp - 1) : x + 8;
  return (c & 0x80) ? x : -x;
}

int32_t g711(const int16_t* pcm, int32_t n, uint8_t* mu, uint8_t* a) {
  int32_t bad = 0;
  for (int32_t c = 0; c < 256; ++c) {
    const int32_t m = mu_decode((uint8_t)c);
    bad += mu_decode(mu_encode(m)) != m;
    const int32_t l = a_decode((uint8_t)c);
    bad += a_decode(a_encode(l)) != l;
  }
  for (int32_t i = 0; i < n; ++i) {
    mu[i] = mu_encode(pcm[i]);
    a[i] = a_encode(pcm[i]);
  }
  return bad;
}
