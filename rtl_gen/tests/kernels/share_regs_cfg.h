// Register sharing across blocks (rtl_gen's default): share_regs_cfg has
// values that live through loops that are not pipelined (one with an early
// exit), across both arms of branches and a switch, from an outer loop body
// into its inner loop, and through a pipelined loop; and phis of loops and
// joins, which share registers of their own. share_regs_cfg_ns is the same
// source built with --no-share-registers.
#pragma once

#include <cstdint>

// a[0..n) (n >= 0; a[0], a[1] read even when n < 2: pass at least 2);
// writes y[0..n) and out[0..7].
void share_regs_cfg(const int32_t* a, int n, int32_t sel, double* y, int32_t out[8]);
void share_regs_cfg_ns(const int32_t* a, int n, int32_t sel, double* y, int32_t out[8]);
