// Parameters read and written inside pipelined loops, built plain (one port:
// a read and a write per iteration, II 2) and with --dual-port (II 1).
#pragma once

#include <cstdint>

// y[k] += w * x[k] for k < n: one entry per iteration (NAVION_INDEPENDENT);
// y[0] is doubled before the loop (a read and a write outside it).
void dual_axpy(const double* x, double* y, int n, double w);
void dual_axpy_dp(const double* x, double* y, int n, double w);

// bins[v[k] & 7] += k + 1 for k < n: the same bin in consecutive iterations
// (a memory recurrence the schedule keeps).
void dual_bins(const uint8_t* v, int n, int32_t* bins);
void dual_bins_dp(const uint8_t* v, int n, int32_t* bins);
