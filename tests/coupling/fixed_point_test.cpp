// The fixed-point loop of Fig. 2 on scalar and vector linear models x = a x + b, whose fixed point
// b / (1 - a) and divergence condition (a > 1) are known in closed form.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "propopt/coupling/aeroelastic_loop.hpp"

namespace propopt {
namespace {

FixedPointMap scalar(double a, double b) {
  return [a, b](const Eigen::VectorXd& x) { return Eigen::VectorXd(a * x.array() + b); };
}

TEST(FixedPoint, ContractingScalarMapConvergesToClosedForm) {
  FixedPointSettings s;
  s.tolerance = 1e-12;
  s.aitken = false;
  const auto r = solve_fixed_point(scalar(0.5, 1.0), Eigen::VectorXd::Zero(1), s);
  EXPECT_NEAR(r.x[0], 2.0, 1e-11);  // b / (1 - a)
  EXPECT_GT(r.passes, 30);          // plain iteration: error halves per pass
  EXPECT_NEAR(r.gain, 0.5, 1e-6);
}

TEST(FixedPoint, AitkenSolvesALinearScalarMapInThreePasses) {
  FixedPointSettings s;
  s.tolerance = 1e-12;
  const auto r = solve_fixed_point(scalar(0.8, 1.0), Eigen::VectorXd::Zero(1), s);
  EXPECT_NEAR(r.x[0], 5.0, 1e-10);  // omega = 1 / (1 - a) is exact after one secant step
  EXPECT_LE(r.passes, 3);
}

TEST(FixedPoint, OscillatingMapNeedsRelaxationOrAitken) {
  FixedPointSettings plain;
  plain.aitken = false;
  plain.max_passes = 200;
  plain.tolerance = 1e-10;
  EXPECT_THROW(solve_fixed_point(scalar(-1.5, 1.0), Eigen::VectorXd::Zero(1), plain), FixedPointError);
  plain.relaxation = 0.4;  // x_{k+1} = x + 0.4 (G(x) - x): gain 1 + 0.4 (a - 1) = 0
  const auto relaxed = solve_fixed_point(scalar(-1.5, 1.0), Eigen::VectorXd::Zero(1), plain);
  EXPECT_NEAR(relaxed.x[0], 0.4, 1e-10);
  FixedPointSettings aitken;
  aitken.tolerance = 1e-10;
  EXPECT_NEAR(solve_fixed_point(scalar(-1.5, 1.0), Eigen::VectorXd::Zero(1), aitken).x[0], 0.4, 1e-9);
}

TEST(FixedPoint, GainAboveOneIsDivergenceWithOrWithoutAitken) {
  for (const bool aitken : {false, true}) {
    FixedPointSettings s;
    s.aitken = aitken;
    EXPECT_THROW(solve_fixed_point(scalar(1.2, 1.0), Eigen::VectorXd::Zero(1), s), FixedPointDivergence)
        << "aitken " << aitken;
  }
}

TEST(FixedPoint, ExceedingTheTwistLimitIsDivergence) {
  FixedPointSettings s;
  s.divergence_limit = 3.0;
  EXPECT_THROW(solve_fixed_point(scalar(0.5, 2.0), Eigen::VectorXd::Zero(1), s), FixedPointDivergence);  // x* = 4 > 3
}

TEST(FixedPoint, IterationLimitIsNonConvergenceAndNaNIsReported) {
  FixedPointSettings s;
  s.aitken = false;
  s.max_passes = 5;
  try {
    solve_fixed_point(scalar(0.9, 1.0), Eigen::VectorXd::Zero(1), s);
    FAIL() << "no exception";
  } catch (const FixedPointNonConvergence& e) {
    EXPECT_EQ(e.passes, 5);
  }
  const FixedPointMap nan = [](const Eigen::VectorXd& x) { return Eigen::VectorXd(x.array() / 0.0 * 0.0); };
  EXPECT_THROW(solve_fixed_point(nan, Eigen::VectorXd::Zero(2), FixedPointSettings{}), FixedPointNotFinite);
}

TEST(FixedPoint, CoupledVectorMapMatchesTheLinearSolve) {
  // x = A x + b with the spectral radius of A 0.7: the loop must reach (I - A)^-1 b.
  Eigen::Matrix3d A;
  A << 0.3, 0.2, 0.1, 0.1, 0.4, 0.1, 0.0, 0.2, 0.5;
  const Eigen::Vector3d b(1.0, -2.0, 0.5);
  const FixedPointMap G = [&](const Eigen::VectorXd& x) { return Eigen::VectorXd(A * x + b); };
  FixedPointSettings s;
  s.tolerance = 1e-12;
  const auto r = solve_fixed_point(G, Eigen::VectorXd::Zero(3), s);
  const Eigen::Vector3d exact = (Eigen::Matrix3d::Identity() - A).lu().solve(b);
  EXPECT_LT((r.x - exact).lpNorm<Eigen::Infinity>(), 1e-10);
}

TEST(FixedPoint, BadSettingsAreRejectedNamingTheField) {
  FixedPointSettings s;
  s.relaxation = 0.0;
  try {
    s.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("relaxation"), std::string::npos);
  }
}

}  // namespace
}  // namespace propopt
