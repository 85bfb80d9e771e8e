#include "navion/sm/sm_tops.h"

using namespace navion::tops;
using navion::kernels::fc::word;

extern "C" void navion_sm_small_top(const word left[kSmSmallWords], const word right[kSmSmallWords],
                                    const sm_coord x[kSmSmallFeatures],
                                    const sm_coord y[kSmSmallFeatures],
                                    sm_disp disparity[kSmSmallFeatures],
                                    std::uint8_t row_offset[kSmSmallFeatures],
                                    std::uint8_t status[kSmSmallFeatures], int count, int max_ssd,
                                    int min_contrast, int min_disp, int max_disp, int subpixel) {
  const navion::kernels::sm::params prm{max_ssd, min_contrast, min_disp, max_disp, subpixel};
  navion::kernels::stereo_match<kSmSmallRows, kSmSmallCols, kSmTemplateCols, kSmTemplateRows,
                                kSmSearchCols, kSmSearchRows, kSmSmallFeatures>(
      left, right, x, y, disparity, row_offset, status, count, prm);
}
