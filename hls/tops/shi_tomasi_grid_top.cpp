#include "shi_tomasi_grid_top.h"

using namespace navion::tops;

extern "C" int navion_fd_detect_top(const std::uint8_t pixels[480 * 752],
                                    std::uint16_t cand_x[1820], std::uint16_t cand_y[1820],
                                    fd_score cand_score[1820], std::uint8_t cand_count[35],
                                    int border, int quality_raw, int min_score) {
  const navion::kernels::fd::params prm{border, quality_raw, min_score, 0};
  return navion::kernels::fd_detect<480, 752, 7, 5, 52>(pixels, cand_x, cand_y, cand_score,
                                                        cand_count, prm);
}

extern "C" int navion_fd_select_top(const std::uint16_t cand_x[1820],
                                    const std::uint16_t cand_y[1820],
                                    const std::uint8_t cand_count[35], const fd_coord ex_x[200],
                                    const fd_coord ex_y[200], int n_existing, int needed,
                                    std::uint16_t out_x[200], std::uint16_t out_y[200],
                                    int min_dist2) {
  const navion::kernels::fd::params prm{0, 0, 0, min_dist2};
  return navion::kernels::fd_select<480, 752, 7, 5, 52, 200>(cand_x, cand_y, cand_count, ex_x, ex_y,
                                                             n_existing, needed, out_x, out_y, prm);
}

extern "C" int navion_fd_detect_small_top(const std::uint8_t pixels[48 * 64],
                                          std::uint16_t cand_x[64], std::uint16_t cand_y[64],
                                          fd_score cand_score[64], std::uint8_t cand_count[8],
                                          int border, int quality_raw, int min_score) {
  const navion::kernels::fd::params prm{border, quality_raw, min_score, 0};
  return navion::kernels::fd_detect<48, 64, 4, 2, 8>(pixels, cand_x, cand_y, cand_score, cand_count,
                                                     prm);
}

extern "C" int navion_fd_select_small_top(const std::uint16_t cand_x[64],
                                          const std::uint16_t cand_y[64],
                                          const std::uint8_t cand_count[8], const fd_coord ex_x[16],
                                          const fd_coord ex_y[16], int n_existing, int needed,
                                          std::uint16_t out_x[16], std::uint16_t out_y[16],
                                          int min_dist2) {
  const navion::kernels::fd::params prm{0, 0, 0, min_dist2};
  return navion::kernels::fd_select<48, 64, 4, 2, 8, 16>(cand_x, cand_y, cand_count, ex_x, ex_y,
                                                         n_existing, needed, out_x, out_y, prm);
}

extern "C" void navion_fd_refine_top(const std::uint8_t pixels[480 * 752], const std::uint16_t x[200],
                                     const std::uint16_t y[200], int n, fd_coord out_x[200],
                                     fd_coord out_y[200], int iterations, int eps2_raw) {
  const navion::kernels::fd::refine_params prm{iterations, eps2_raw};
  navion::kernels::fd_refine<480, 752, kFdRefineHalfWindow, 200>(pixels, x, y, n, out_x, out_y,
                                                                 prm);
}

extern "C" void navion_fd_refine_small_top(const std::uint8_t pixels[48 * 64],
                                           const std::uint16_t x[16], const std::uint16_t y[16],
                                           int n, fd_coord out_x[16], fd_coord out_y[16],
                                           int iterations, int eps2_raw) {
  const navion::kernels::fd::refine_params prm{iterations, eps2_raw};
  navion::kernels::fd_refine<48, 64, kFdRefineHalfWindow, 16>(pixels, x, y, n, out_x, out_y, prm);
}
