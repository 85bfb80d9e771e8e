// Kernel SO(3) maps against golden/ife/so3.h (Eigen): Exp, Log, the right
// Jacobian and its inverse on rotation vectors from 1e-9 to 3 rad (both
// sides of the small-angle switch), and the quaternion round trip of the
// retraction. Tolerance: 1e-14 in the max norm of the difference (absolute;
// every output has entries of order 1), measured values printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Geometry>

#include "navion/golden/ife/so3.h"
#include "navion/ife/ife_so3.h"

namespace g = navion::golden::so3;
namespace k = navion::kernels::so3k;

namespace {

k::v3<double> kv(const Eigen::Vector3d& v) { return {{v.x(), v.y(), v.z()}}; }
double diff(const k::m3<double>& a, const Eigen::Matrix3d& b) {
  double m = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(a(r, c) - b(r, c)));
  return m;
}

TEST(KernelSo3, MatchesGolden) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1), lg(-9, std::log10(3.0));
  double e_exp = 0, e_log = 0, e_jr = 0, e_jri = 0, e_q = 0;
  for (int n = 0; n < 20000; ++n) {
    const Eigen::Vector3d phi =
        Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized() * std::pow(10.0, lg(rng));
    const Eigen::Matrix3d R = g::Exp(phi);
    e_exp = std::max(e_exp, diff(k::Exp(kv(phi)), R));
    e_jr = std::max(e_jr, diff(k::right_jacobian(kv(phi)), g::right_jacobian(phi)));
    e_jri =
        std::max(e_jri, diff(k::right_jacobian_inverse(kv(phi)), g::right_jacobian_inverse(phi)));
    k::m3<double> Rk;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) Rk(r, c) = R(r, c);
    const k::v3<double> l = k::Log(Rk);
    const Eigen::Vector3d lg_ = g::Log(R);
    for (int c = 0; c < 3; ++c) e_log = std::max(e_log, std::abs(l.a[c] - lg_[c]));
    const Eigen::Matrix3d Rq = Eigen::Quaterniond(R).normalized().toRotationMatrix();
    e_q = std::max(e_q, diff(k::to_matrix(k::normalized(k::to_quaternion(Rk))), Rq));
  }
  std::printf(
      "max |kernel - golden|: Exp %.2e, Log %.2e, Jr %.2e, Jr^-1 %.2e, quaternion round trip "
      "%.2e\n",
      e_exp, e_log, e_jr, e_jri, e_q);
  EXPECT_LE(e_exp, 1e-14);
  EXPECT_LE(e_log, 1e-14);
  EXPECT_LE(e_jr, 1e-14);
  EXPECT_LE(e_jri, 1e-14);
  EXPECT_LE(e_q, 1e-14);
}

}  // namespace
