#include "navion/sm/sm_tops.h"

using namespace navion::tops;
using navion::kernels::fc::word;

extern "C" void navion_sm_top(const word left[kSmWords], const word right[kSmWords],
                              const sm_coord x[kSmFeatures], const sm_coord y[kSmFeatures],
                              sm_disp disparity[kSmFeatures], std::uint8_t row_offset[kSmFeatures],
                              std::uint8_t status[kSmFeatures], int count, int max_ssd,
                              int min_contrast, int min_disp, int max_disp, int subpixel) {
  const navion::kernels::sm::params prm{max_ssd, min_contrast, min_disp, max_disp, subpixel};
  navion::kernels::stereo_match<kSmRows, kSmCols, kSmTemplateCols, kSmTemplateRows, kSmSearchCols,
                                kSmSearchRows, kSmFeatures>(left, right, x, y, disparity,
                                                            row_offset, status, count, prm);
}
