#include "navion/ur/ur_tops.h"

using namespace navion::tops;

extern "C" void navion_ur_fc_small_top(const navion::kernels::fc::word src[kUrSmallWords],
                                       const navion::kernels::ur::node map_x[kUrSmallNodes],
                                       const navion::kernels::ur::node map_y[kUrSmallNodes],
                                       navion::kernels::fc::word words[kUrSmallWords]) {
  navion::kernels::undistort_rectify_compress<kUrSmallRows, kUrSmallCols, kUrGrid>(src, map_x,
                                                                                   map_y, words);
}
