// A global struct of arrays shared by a top and its NAVION_NO_INLINE
// sub-modules (cosim/cosim_global_struct_test.cpp): split into one memory
// per field by navion-split-global-structs.
#pragma once

#include <cstdint>

constexpr int kGsN = 16;

// The statistics the top keeps (nested in its state) and copies out whole.
struct gs_stats {
  uint32_t calls;
  uint16_t hist[8];
  uint8_t last;
  int64_t total;
};

// op 0 resets the state; op 1 takes one block of in[]: both ping-pong
// buffers, the histogram and the running total advance; *out gets the
// statistics after the call, and the return value a checksum of the state.
uint32_t gs_state(int op, const int16_t in[kGsN], gs_stats* out);
