// The BE step kernel (be_gn_step.h through navion_be_step_top, C simulation)
// against golden's damped Gauss-Newton step (Smoother::solve_step, written
// out in step_cases.h on golden's BlockSystem::damp and BlockCholesky) on
// the systems of step_cases.h: success, attempts, every attempt's reason and
// failed row exact; pivots, step norms, the damping and dx within 1e-9
// relative (dx relative to its largest entry); the convergence flag and |dx|
// against golden's dx.norm() < step_tolerance. Also the same with a tighter
// retry budget (2 retries) and a step bound that rejects the first step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "navion/be/be_tops.h"
#include "step_cases.h"

using namespace navion::test;
namespace bk = navion::kernels::be;

namespace {

double rel(double a, double b) {
  const double s = std::max({std::abs(a), std::abs(b), 1e-300});
  return std::abs(a - b) / s;
}

// Within 1e-9 relative, or both NaN, or equal (infinities, zeros).
bool close(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return a == b || rel(a, b) <= 1e-9;
}

void check(const StepCase& c, const gb::BeParams& p) {
  SCOPED_TRACE(c.label);
  const int m = c.m;
  auto sys = std::make_unique<be_system>(), work = std::make_unique<be_system>();
  band_from_dense(*sys, c.H, c.e, m);
  const bk::step_params sp = step_params_of(p);
  double dx[300], val[kBeStepValWords];
  int rep[kBeStepRepWords];
  navion_be_step_top(sys.get(), work.get(), c.n, &sp, dx, rep, val);
  const GoldenStep g = golden_step(c.H.topLeftCorner(15 * m, 15 * m), c.e.head(15 * m), p);

  EXPECT_EQ(rep[bk::kStepOk], g.ok ? 1 : 0);
  ASSERT_EQ(rep[bk::kStepAttempts], g.attempts);
  for (int a = 0; a < g.attempts; ++a) {
    SCOPED_TRACE("attempt " + std::to_string(a));
    EXPECT_EQ(rep[bk::kStepReason + 2 * a], g.reason[a]);
    EXPECT_EQ(rep[bk::kStepReason + 2 * a + 1], g.row[a]);
    const double* v = &val[bk::kStepAttempt + 4 * a];
    EXPECT_TRUE(close(v[0], g.min_pivot[a]))
        << "min pivot " << v[0] << " golden " << g.min_pivot[a];
    EXPECT_TRUE(close(v[1], g.max_pivot[a]))
        << "max pivot " << v[1] << " golden " << g.max_pivot[a];
    EXPECT_TRUE(close(v[2], g.rot[a])) << "rotation " << v[2] << " golden " << g.rot[a];
    EXPECT_TRUE(close(v[3], g.pos[a])) << "position " << v[3] << " golden " << g.pos[a];
  }
  EXPECT_TRUE(close(val[bk::kStepLambda], g.lambda))
      << val[bk::kStepLambda] << " golden " << g.lambda;
  double worst = 0;
  if (g.ok) {
    const double scale = std::max(g.dx.cwiseAbs().maxCoeff(), 1e-300);
    for (int k = 0; k < 15 * m; ++k) worst = std::max(worst, std::abs(dx[k] - g.dx(k)) / scale);
    EXPECT_LE(worst, 1e-9) << "dx differs from golden's by " << worst << " of its largest entry";
    EXPECT_TRUE(close(val[bk::kStepNorm], g.dx.norm()))
        << val[bk::kStepNorm] << " golden " << g.dx.norm();
    EXPECT_EQ(rep[bk::kStepConverged], g.dx.norm() < p.step_tolerance ? 1 : 0);
  } else {
    EXPECT_EQ(rep[bk::kStepConverged], 0);
    EXPECT_EQ(val[bk::kStepNorm], 0.0);
  }
  for (int k = g.ok ? 15 * m : 0; k < 300; ++k) ASSERT_EQ(dx[k], 0.0) << "dx[" << k << "]";
  std::printf("%-24s ok %d attempts %d reasons", c.label.c_str(), rep[bk::kStepOk],
              rep[bk::kStepAttempts]);
  for (int a = 0; a < rep[bk::kStepAttempts]; ++a) std::printf(" %d", rep[bk::kStepReason + 2 * a]);
  std::printf("  |dx| %.6g, dx rel. error %.3g\n", val[bk::kStepNorm], worst);
}

TEST(BeStep, AgainstGoldenDefaults) {
  const gb::BeParams p;
  for (const StepCase& c : step_cases()) check(c, p);
}

TEST(BeStep, AgainstGoldenFewRetriesTightBounds) {
  gb::BeParams p;
  p.damping_retries = 2;
  p.damping_initial = 1e-3;
  p.damping_factor = 10.0;
  const std::vector<StepCase> cases = step_cases();
  // The step bound at 80 % of the undamped step's rotation: rejected first,
  // accepted once damping has shrunk it.
  const GoldenStep g0 = golden_step(cases[0].H, cases[0].e, p);
  ASSERT_TRUE(g0.ok);
  p.max_step_rotation = 0.8 * g0.rot[0];
  p.step_tolerance = 1e9;  // every good step converged
  for (const StepCase& c : cases) check(c, p);
}

// Every branch is reached by the cases (else the comparison proves less).
TEST(BeStep, CasesReachEveryBranch) {
  const gb::BeParams p;
  bool good0 = false, damped_good = false, exhausted = false, implausible = false, notpos = false,
       ill = false;
  for (const StepCase& c : step_cases()) {
    const GoldenStep g = golden_step(c.H.topLeftCorner(15 * c.m, 15 * c.m), c.e.head(15 * c.m), p);
    good0 = good0 || (g.ok && g.attempts == 1);
    damped_good = damped_good || (g.ok && g.attempts > 2);
    exhausted = exhausted || (!g.ok && g.attempts == p.damping_retries + 1);
    for (int r : g.reason) {
      implausible = implausible || r == bk::kStepImplausible;
      notpos = notpos || r == bk::kStepNotPositive;
      ill = ill || r == bk::kStepIllConditioned;
    }
  }
  EXPECT_TRUE(good0);
  EXPECT_TRUE(damped_good);
  EXPECT_TRUE(exhausted);
  EXPECT_TRUE(implausible);
  EXPECT_TRUE(notpos);
  EXPECT_TRUE(ill);
}

}  // namespace
