// Test inputs of the geometry top (chip_geometry_csim_test,
// chip_geometry_cosim_test): the calibration of the register map's reset
// values widened from binary32 as the chip does, batches of points, and the
// bit-pattern comparison of doubles that prints the first mismatch.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "navion/chip/chip_regmap.h"
#include "navion/chip/chip_tops.h"

namespace navion::test {

using namespace navion::kernels::chip;

inline double reset_f32(int index) {
  float f;
  const std::uint32_t w = navion::chip::kRegReset[index];
  std::memcpy(&f, &w, sizeof f);
  return static_cast<double>(f);
}

// cam0 of the register map's reset values (the EuRoC left camera).
inline geom_camera reset_cam0() {
  namespace reg = navion::chip::reg;
  return {reset_f32(reg::CAM0_FU), reset_f32(reg::CAM0_FV), reset_f32(reg::CAM0_CU),
          reset_f32(reg::CAM0_CV), reset_f32(reg::CAM0_K1), reset_f32(reg::CAM0_K2),
          reset_f32(reg::CAM0_P1), reset_f32(reg::CAM0_P2)};
}

// The rectified left camera of the register map's reset values.
inline geom_rectification reset_rectification() {
  namespace reg = navion::chip::reg;
  geom_rectification r{};
  const double f = reset_f32(reg::RECT_F);
  const double K[9] = {f, 0, reset_f32(reg::RECT_CX0), 0, f, reset_f32(reg::RECT_CY), 0, 0, 1};
  for (int i = 0; i < 9; ++i) {
    r.K_left[i] = K[i];
    r.R_rl_c0[i] = reset_f32(reg::RECT_R_RL_C0_00 + i);
  }
  r.baseline = reset_f32(reg::RECT_BASELINE);
  return r;
}

// The outputs of one top call.
struct GeomRun {
  int ret = -1;
  std::vector<double> out = std::vector<double>(3 * kGeomMaxPoints);
  std::vector<int> flag = std::vector<int>(kGeomMaxPoints);
  std::vector<geom_stereo_point> sp = std::vector<geom_stereo_point>(kGeomMaxPoints);
};

// Pre-fills a run's outputs with a recognisable pattern (words a top leaves
// alone keep it).
inline void fill_pattern(GeomRun& r) {
  const std::uint64_t tag = 0x7FF4DEADBEEF0000ull;
  for (std::size_t i = 0; i < r.out.size(); ++i) {
    const std::uint64_t w = tag | i;
    std::memcpy(&r.out[i], &w, sizeof w);
  }
  for (std::size_t i = 0; i < r.flag.size(); ++i) r.flag[i] = -1000 - static_cast<int>(i);
  std::memset(static_cast<void*>(r.sp.data()), 0xA5, r.sp.size() * sizeof(geom_stereo_point));
}

inline std::uint64_t bits(double d) {
  std::uint64_t w;
  std::memcpy(&w, &d, sizeof w);
  return w;
}

// Counts bit-pattern mismatches of doubles; prints the first one of each
// tally with both values. With any_nan, a NaN matches any NaN (LLVM leaves
// the sign and payload of a NaN result unspecified, so two compilations of
// one expression may differ there).
struct BitTally {
  std::string name;
  bool any_nan = false;
  long compared = 0, mismatches = 0;
  void check(double got, double want, const std::string& where) {
    ++compared;
    if (bits(got) == bits(want)) return;
    if (any_nan && got != got && want != want) return;
    if (mismatches++ == 0)
      std::printf("%s: first mismatch at %s: got %.17g (0x%016llx), want %.17g (0x%016llx)\n",
                  name.c_str(), where.c_str(), got, static_cast<unsigned long long>(bits(got)),
                  want, static_cast<unsigned long long>(bits(want)));
  }
  void check_int(long got, long want, const std::string& where) {
    ++compared;
    if (got == want) return;
    if (mismatches++ == 0)
      std::printf("%s: first mismatch at %s: got %ld, want %ld\n", name.c_str(), where.c_str(), got,
                  want);
  }
};

}  // namespace navion::test
