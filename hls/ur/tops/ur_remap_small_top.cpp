#include "navion/ur/ur_tops.h"

using namespace navion::tops;

extern "C" void navion_ur_small_top(const navion::kernels::fc::word src[kUrSmallWords],
                                    const navion::kernels::ur::node map_x[kUrSmallNodes],
                                    const navion::kernels::ur::node map_y[kUrSmallNodes],
                                    std::uint8_t out[kUrSmallRows * kUrSmallCols]) {
  navion::kernels::undistort_rectify<kUrSmallRows, kUrSmallCols, kUrGrid>(src, map_x, map_y, out);
}
