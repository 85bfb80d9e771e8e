// The UR remap grid of a rectified camera from golden's remap tables: the
// table of a frame one pixel larger (so the last node row and column exist)
// sampled every 2^G pixels and converted to the kernel's node format.
#pragma once

#include <vector>

#include "navion/golden/vfe/rectify.h"
#include "navion/ur/ur_remap.h"

namespace navion::test {

struct UrGrid {
  std::vector<kernels::ur::node> x, y;
  int rows = 0, cols = 0;  // nodes
};

inline UrGrid ur_grid(const golden::PinholeRadtan& cam, const Eigen::Matrix3d& R_rect_cam,
                      const Eigen::Matrix3d& K_rect, int g) {
  golden::PinholeRadtan big = cam;
  big.width = cam.width + 1;
  big.height = cam.height + 1;
  const golden::vfe::RemapTable t = golden::vfe::make_remap_table(big, R_rect_cam, K_rect);
  UrGrid grid;
  const int cell = 1 << g;
  grid.rows = cam.height / cell + 1;
  grid.cols = cam.width / cell + 1;
  for (int i = 0; i < grid.rows; ++i)
    for (int j = 0; j < grid.cols; ++j) {
      grid.x.push_back(kernels::ur::to_node(t.map_x(i * cell, j * cell)));
      grid.y.push_back(kernels::ur::to_node(t.map_y(i * cell, j * cell)));
    }
  return grid;
}

}  // namespace navion::test
