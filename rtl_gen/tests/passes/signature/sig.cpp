// A kernel with a scalar, a pointer, an array reference and a return value.
#include <cstdint>

int64_t sig(int32_t gain, const int16_t* samples, int32_t (&out)[8]) {
  int64_t s = 0;
  for (int i = 0; i < 8; ++i) {
    out[i] = samples[i] * gain;
    s += out[i];
  }
  return s;
}
