#include "navion/chip/chip_tops.h"

using namespace navion::kernels::chip;

NAVION_KERNEL_BEGIN

extern "C" int navion_chip_geometry_top(int op, int n, const geom_params* prm,
                                        const geom_point in[kGeomMaxPoints],
                                        double out[3 * kGeomMaxPoints], int flag[kGeomMaxPoints],
                                        geom_stereo_point sp[kGeomMaxPoints]) {
  if (op < kGeomNormalize || op > kGeomStereo || n < 0 || n > kGeomMaxPoints) return 0;
  const geom_camera cam = prm->cam;
  // Golden's 20 steps for bearing() and predict_from_rotation, the UR
  // setting for pixel_to_normalized and rectify_point.
  const int iterations =
      op == kGeomBearing || op == kGeomPredict ? kGeomDefaultIterations : prm->iterations;
  double M[9];
  rect_matrix(prm->rect.K_left, prm->rect.R_rl_c0, M);
geom_points:
  for (int k = 0; k < kGeomMaxPoints; ++k) {
    if (k >= n) break;
    const double px = in[k].x, py = in[k].y;
    double* o = out + 3 * k;
    if (op == kGeomStereo) {
      point_from_disparity(prm->rect, px, py, in[k].disparity, in[k].row_shift, in[k].status,
                           sp[k]);
      flag[k] = sp[k].status;
      continue;
    }
    double x, y;
    pixel_to_normalized(cam, px, py, iterations, x, y);
    double u = x, v = y, w = 0.0;
    int f = 1;
    if (op == kGeomBearing) {
      double b[3];
      bearing_of_normalized(x, y, b);
      u = b[0];
      v = b[1];
      w = b[2];
    } else if (op == kGeomPredict) {
      f = predict_from_normalized(cam, prm->R_curr_prev, px, py, x, y, u, v);
    } else if (op == kGeomRectify) {
      rectify_normalized(M, x, y, u, v);
    }
    o[0] = u;
    o[1] = v;
    o[2] = w;
    flag[k] = f;
  }
  return n;
}

NAVION_KERNEL_END
