#include "df_kernels.h"

// The running sum of in[i] * scale into dst.
NAVION_NO_INLINE static void sa_prefix(const int32_t in[32], int32_t dst[32], int32_t scale) {
  int32_t acc = 0;
  for (int i = 0; i < 32; ++i) {
    acc += in[i] * scale;
    dst[i] = acc;
  }
}

// FNV-1a over the words of src.
NAVION_NO_INLINE static uint32_t sa_check(const int32_t src[32]) {
  uint32_t h = 2166136261u;
  for (int i = 0; i < 32; ++i) h = (h ^ uint32_t(src[i])) * 16777619u;
  return h;
}

uint32_t df_sub_arrays(const int32_t in[32], int32_t out[32]) {
  int32_t tmp[32];
  sa_prefix(in, tmp, 3);  // a port read by the callee, the caller's RAM written by it
  for (int i = 0; i < 32; ++i) tmp[i] -= i;  // the caller's own accesses between the calls
  sa_prefix(tmp, out, -1);                   // the RAM read, a port written
  return sa_check(out) ^ sa_check(tmp);
}
