#pragma once
// One block of independent binary64 work for the unit limits
// (--fp64-units): eight products, their sums, two quotients and a root, on
// scalar operands (all available in the first state). Without limits the
// eight products start in one state (eight fp64_mul units); built as
// fp_limit_lim with add=1,mul=2,div=1,sqrt=1 the scheduler spreads them
// over more states.
void fp_limit(double a, double b, double c, double d, double e, double f, double g, double h,
              double* y);
