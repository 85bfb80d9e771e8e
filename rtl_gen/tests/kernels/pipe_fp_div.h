#pragma once
// y[i] = b[i] / (sqrt(|a[i]|) + 1) + a[i] / b[i], requested at II 1: two
// binary64 dividers and a square root inside a pipelined loop. Each is its
// own iterative unit, so the loop's II is the root's latency (30 cycles at
// 10 ns); the first quotient starts after the root, at an offset beyond
// the II, so each iteration must start it from its own pipeline stage.
void pipe_fp_div(const double* a, const double* b, double* y, int n);
