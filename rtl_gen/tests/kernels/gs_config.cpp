#include "gs_config.h"

#include <cstring>

#include "navion/hls_pragmas.h"

namespace {

struct gc_memory {
  int configured;
  gc_camera cam;
  gc_params prm;
  int max_iterations;
};

gc_memory g_gc;

double word(uint32_t w) {
  float f;
  std::memcpy(&f, &w, sizeof f);
  return double(f);
}

}  // namespace

NAVION_NO_INLINE static double gc_evaluate(const gc_camera& cam, const gc_params& prm, double x,
                                           double out[16]) {
  for (int k = 0; k < 9; ++k) out[k] = cam.R[k] * x + prm.vision.sigma;
  out[9] = cam.t[0] + cam.t[1] * cam.t[2];
  out[10] = cam.f * prm.vision.huber + cam.cx - cam.cy;
  out[11] = prm.vision.outlier + prm.vision.min_depth * prm.vision.max_depth;
  out[12] = prm.vision.parallax - prm.vision.condition + double(prm.vision.iterations);
  out[13] = double(prm.vision.stereo) * cam.baseline;
  out[14] = prm.gyro_walk * prm.accel_walk + prm.gravity;
  out[15] = prm.floor / prm.limit;
  return out[10] + out[14];
}

uint32_t gs_config(int op, const gc_camera* cam, const uint32_t regs[14], double x,
                   double out[16]) {
  gc_memory& m = g_gc;
  if (op == 0) {
    m.cam = *cam;
    gc_vision& v = m.prm.vision;
    v.sigma = word(regs[0]);
    v.huber = word(regs[1]);
    v.outlier = word(regs[2]);
    v.min_depth = word(regs[3]);
    v.max_depth = word(regs[4]);
    v.parallax = word(regs[5]);
    v.condition = word(regs[6]);
    m.prm.gyro_walk = word(regs[7]);
    m.prm.accel_walk = word(regs[8]);
    m.prm.gravity = word(regs[9]);
    m.prm.floor = word(regs[10]);
    m.prm.limit = word(regs[11]);
    v.iterations = int(regs[12]);
    v.stereo = int(regs[13] & 1u);
    m.max_iterations = int(regs[12]) + 1;
    m.configured = 1;
    return 0;
  }
  if (!m.configured) return 1;
  const double s = gc_evaluate(m.cam, m.prm, x, out);
  uint64_t b = 0;
  std::memcpy(&b, &s, sizeof b);
  return uint32_t(b ^ (b >> 32)) ^ uint32_t(m.max_iterations);
}
