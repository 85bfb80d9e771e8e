#include "navion/be/be_tops.h"

using namespace navion::tops;
namespace bk = navion::kernels::be;

extern "C" void navion_be_linearize_top(const be_window* w, const be_track_store* tracks,
                                        const be_camera* cam, const be_params* prm, int only_oldest,
                                        be_system* sys, int report[9], double* cost) {
  static be_landmark scratch;  // a landmark's status, point and cost (its H and e stay unused:
                               // band_sink streams into sys)
  const bk::lin_report<double> r =
      bk::linearize_window(*w, *tracks, *cam, *prm, only_oldest != 0, *sys, scratch);
  for (int k = 0; k < 7; ++k) report[k] = r.status[k];
  report[7] = r.vision_factors;
  report[8] = r.imu_failed;
  *cost = r.cost;
}
