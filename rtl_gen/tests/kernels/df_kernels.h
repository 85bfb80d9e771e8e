// Dataflow regions (NAVION_DATAFLOW) and stream ports for the co-simulation
// tests (cosim/cosim_dataflow_test.cpp).
#pragma once

#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/stream.h"

constexpr int kDfN = 48;

// in -> (x * 3 + 1) -> a slow stage with a division per element -> out.
void df_chain(const uint8_t in[kDfN], uint32_t out[kDfN], uint32_t gain);
// One writer; the smallest chain: in -> stream -> out.
void df_pair(const int32_t in[kDfN], int32_t out[kDfN]);
// split -> two workers (even and odd elements) -> join.
void df_fork_join(const int16_t in[kDfN], int32_t out[kDfN]);
// A process fills an array declared in the region; the next one reads it
// back in reverse order (it starts when the writer is done).
void df_buffer(const uint16_t in[kDfN], uint32_t out[kDfN]);
// split writes even elements to `lo` and odd ones to `hi`; join reads all of
// `lo` first: with FIFOs of depth 2 the hardware deadlocks (C simulation,
// sequential, does not).
void df_deadlock(const int16_t in[kDfN], int32_t out[kDfN]);
// A kernel with stream parameters: n words in, a running sum out per word.
void df_stream_sum(navion::stream<uint16_t, 4>& in, navion::stream<uint32_t, 4>& out, int n);
// A region whose middle process is itself a region (hierarchy two deep).
void df_nested(const int32_t in[kDfN], int32_t out[kDfN]);

// A NAVION_NO_INLINE function called at two places of a loop: two instances
// of its module, started and waited for by the caller's FSM.
uint32_t df_sub_calls(const uint32_t a[16], const uint32_t b[16], uint32_t out[16]);

// Arrays handed to NAVION_NO_INLINE functions: the caller's RAM written and
// read by a callee, the top's ports read and written by one.
uint32_t df_sub_arrays(const int32_t in[32], int32_t out[32]);
// A sub-module writing the caller's array of 20-bit fixed values (byte lanes).
int32_t df_sub_lanes(const int16_t in[16], int32_t out[16]);
