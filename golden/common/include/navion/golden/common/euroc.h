// The EuRoC MAV stereo cameras (navion::euroc_calibration()) as camera models, for
// tests and generated sequences that stand in for the dataset.
#pragma once

#include "navion/golden/common/camera.h"

namespace navion::golden {

PinholeRadtan euroc_cam0();
PinholeRadtan euroc_cam1();

}  // namespace navion::golden
