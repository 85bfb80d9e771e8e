#pragma once
// y[i] = a[i] b[i] + a[i] a[i] + b[i] b[i] - 2 a[i], requested at II 1:
// three products and three sums per iteration. Built as pipe_fp_limit_lim
// with add=1,mul=2 the loop reaches II 3 (three sums on one adder), its
// ResMII from the limit.
void pipe_fp_limit(const double* a, const double* b, double* y, int n);
