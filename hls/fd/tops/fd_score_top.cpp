#include "navion/fd/fd_tops.h"

using namespace navion::tops;

extern "C" std::uint32_t navion_shi_tomasi_top(const std::uint8_t pixels[kScoreRows * kScoreCols],
                                               score_t scores[kScoreRows * kScoreCols]) {
  const score_t best = navion::kernels::shi_tomasi_score<kScoreRows, kScoreCols>(pixels, scores);
  return static_cast<std::uint32_t>(best.raw());
}
