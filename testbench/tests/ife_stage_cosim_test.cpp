// Stage ife=rtl (the IFE top's Verilated model behind the stage adapter)
// against ife=csim on the same frame-by-frame appends: every double of the
// keyframe interval's preintegration bit-identical, and the cycles counted
// in the stage's stats. Label cosim (about 48k cycles per IMU step).
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>

#include "backend_stages.h"

namespace {

using namespace navion;
namespace gi = golden::ife;

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

TEST(IfeStageCosim, RtlEqualsCsimBitForBit) {
  gi::ImuParams p;
  const auto c = stages::make_ife_csim(p);
  const auto r = stages::make_ife_rtl(p);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<ImuSample> s;
  for (int k = 0; k < 12; ++k) {
    ImuSample x;
    x.t_ns = 1'000'000'000LL + 5'000'000LL * k + static_cast<std::int64_t>(300'000 * u(rng));
    for (int a = 0; a < 3; ++a)
      x.gyro[a] = 1.2 * u(rng), x.accel[a] = (a == 2 ? 9.81 : 0.0) + 2.0 * u(rng);
    s.push_back(x);
  }
  const gi::Vec3 bg(0.01, -0.02, 0.005), ba(0.1, -0.05, 0.2);
  c->reset(bg, ba);
  r->reset(bg, ba);
  // Two frames of 25 ms.
  for (int f = 0; f < 2; ++f) {
    const std::int64_t a = 1'002'000'000LL + 25'000'000LL * f, b = a + 25'000'000LL;
    c->integrate(s, a, b);
    r->integrate(s, a, b);
  }
  const gi::Preintegration& pc = c->keyframe();
  const gi::Preintegration& pr = r->keyframe();
  EXPECT_EQ(pr.steps(), pc.steps());
  EXPECT_GE(pc.steps(), 10);
  EXPECT_TRUE(same_bits(pr.delta_R(), pc.delta_R()));
  EXPECT_TRUE(same_bits(pr.delta_v(), pc.delta_v()));
  EXPECT_TRUE(same_bits(pr.delta_p(), pc.delta_p()));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(pr.delta_t()), std::bit_cast<std::uint64_t>(pc.delta_t()));
  for (const auto& [x, y] : {std::pair{&pr.dR_dbg(), &pc.dR_dbg()},
                             {&pr.dv_dbg(), &pc.dv_dbg()},
                             {&pr.dv_dba(), &pc.dv_dba()},
                             {&pr.dp_dbg(), &pc.dp_dbg()},
                             {&pr.dp_dba(), &pc.dp_dba()}})
    EXPECT_TRUE(same_bits(*x, *y));
  EXPECT_TRUE(same_bits(pr.covariance(), pc.covariance()));
  EXPECT_TRUE(same_bits(pr.covariance15(), pc.covariance15()));
  EXPECT_EQ(r->stats().implementation, "rtl");
  EXPECT_EQ(r->stats().calls, 1u);
  EXPECT_GT(r->stats().cycles, 0u);
  std::printf("ife=rtl: %d steps, %llu cycles (%.0f per step)\n", pr.steps(),
              static_cast<unsigned long long>(r->stats().cycles),
              static_cast<double>(r->stats().cycles) / pr.steps());
}

}  // namespace
