#pragma once
// y[i] = ((x[i] * c) * x[i]) * 0.25 + x[i], pipelined at II 3: the three
// chained multiplies of one iteration start at offsets 0, 4 and 8 (4-cycle
// multiplier at 10 ns), slots 0, 1 and 2 of the II, so one fp64_mul unit
// serves all three while three iterations are in flight.
void pipe_fp_share(const double* x, double* y, int n, double c);
