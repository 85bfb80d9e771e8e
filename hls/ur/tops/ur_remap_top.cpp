#include "navion/ur/ur_tops.h"

using namespace navion::tops;

extern "C" void navion_ur_top(const navion::kernels::fc::word src[kUrWords],
                              const navion::kernels::ur::node map_x[kUrNodes],
                              const navion::kernels::ur::node map_y[kUrNodes],
                              std::uint8_t out[kUrRows * kUrCols]) {
  navion::kernels::undistort_rectify<kUrRows, kUrCols, kUrGrid>(src, map_x, map_y, out);
}
