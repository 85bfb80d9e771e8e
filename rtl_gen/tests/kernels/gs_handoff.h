// Whole structs of a global handed to NAVION_NO_INLINE sub-modules
// (cosim/cosim_global_struct_test.cpp): a nested struct of mixed fields
// updated in place by reference, and a report with padding filled by a
// sub-module from a function returning it by value. The split global's
// fields become one memory each, bound to the callee's ports field by field
// (global_struct_split.h, the navion.fields bundle).
#pragma once

#include <cstdint>

constexpr int kGhN = 8;

// A running accumulator: mixed widths, an array among scalars.
struct gh_acc {
  int64_t sum;
  uint16_t count;
  int32_t last[kGhN];
  uint8_t flags;
  double scaled;  // sum of in[i] * gain
};

// What one step reports (4 bytes of padding before `largest`).
struct gh_report {
  uint32_t issues;
  int32_t used, small, large, negative;
  int64_t largest;
};

// op 0 resets; op 1 accumulates in[] into the first accumulator (gain
// 0.5), and on every other step into the second too (gain 0.75, a double
// handed to the sub-module), and reports the step; acc_out gets both
// accumulators' sums and counts, scaled_out their scaled sums, *rep_out
// the report; returns a checksum of the state.
uint32_t gs_handoff(int op, const int32_t in[kGhN], int64_t acc_out[4], double scaled_out[2],
                    gh_report* rep_out);
