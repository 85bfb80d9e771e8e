// Register sharing (rtl_gen's default; --no-share-registers turns it off):
// share_regs has three pipelined loops (II 1 on doubles, an FP recurrence at
// II > 1, II 1 on integers), whose value chains share registers, and
// straight-line blocks before, between and after them (one inside a loop
// that is not pipelined), whose values share registers where their lives do
// not overlap. share_regs_ns is the same source built with every register
// its own.
#pragma once

#include <cstdint>

// x[0..n) (n >= 0; x[0], x[1] read even when n < 2: pass at least 2),
// k[0..n); writes y[0..n), z[0..n) and out[0..5].
void share_regs(const double* x, const int32_t* k, int n, double* y, int32_t* z, double out[6]);
void share_regs_ns(const double* x, const int32_t* k, int n, double* y, int32_t* z, double out[6]);
