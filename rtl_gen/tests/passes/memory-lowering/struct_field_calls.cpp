// A global struct split into one memory per field (its parameters mix
// doubles and an int), handed whole to sub-modules. sw_pair reads two fields
// of different sizes: it splits its parameter too, one port per field, each
// bound to the caller's memory of that field. sw_one reads one field: it
// keeps the parameter as one memory of 8-byte words (gravity is word 2),
// which none of the caller's per-field memories can serve, so the call is
// refused at its line.
#include "navion/hls_pragmas.h"

struct sw_params {
  double sigma, huber, gravity;
  int iterations;
};

struct sw_memory {
  int configured;
  sw_params prm;
};

namespace {
sw_memory g_sw;
}

NAVION_NO_INLINE static double sw_pair(const sw_params& p, double x) {
  return p.gravity * x + double(p.iterations);
}

NAVION_NO_INLINE static double sw_one(const sw_params& p, double x) { return p.gravity * x; }

static void sw_configure(double x) {
  g_sw.prm.sigma = x;
  g_sw.prm.huber = 2.0 * x;
  g_sw.prm.gravity = x + 1.0;
  g_sw.prm.iterations = 3;
  g_sw.configured = 1;
}

double struct_field_pair(int op, double x) {
  if (op == 0) {
    sw_configure(x);
    return 0.0;
  }
  return g_sw.configured ? sw_pair(g_sw.prm, x) : 0.0;
}

double struct_field_one(int op, double x) {
  if (op == 0) {
    sw_configure(x);
    return 0.0;
  }
  return g_sw.configured ? sw_one(g_sw.prm, x) : 0.0;
}
