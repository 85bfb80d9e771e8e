#include "navion/golden/common/euroc.h"

namespace navion::golden {

PinholeRadtan euroc_cam0() { return pinhole_radtan(euroc_calibration().cameras[0]); }

PinholeRadtan euroc_cam1() { return pinhole_radtan(euroc_calibration().cameras[1]); }

}  // namespace navion::golden
