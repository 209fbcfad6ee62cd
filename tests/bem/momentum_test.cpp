// Blade element momentum theory against the actuator-disk (Froude) momentum result, and the
// convergence of the midpoint integration with the number of blade elements.
#include <gtest/gtest.h>

#include <cmath>

#include "bem_test_support.hpp"

using bem_test::kDeg;

namespace {

constexpr double kPi = std::numbers::pi;

// A blade designed for uniform axial induction `a` with a zero-drag section (cl = 2 pi alpha)
// at alpha = 5 deg: with no drag, blade element and momentum theory give tan^2(phi) =
// [a'/(1-a')] / [a/(1+a)], i.e. a'(1-a') (omega r)^2 = a(1+a) V^2, then
// sigma = 4 sin^2(phi) a / ((1+a) cl cos(phi)). The loading is then that of an actuator disk.
bem::Propeller uniform_induction_blade(double a, double J, int blades) {
  bem::Propeller p;
  p.diameter = 2.0;
  p.blades = blades;
  p.hub_radius_over_R = 0.2;
  const double cl = 2.0 * kPi * 5.0 * kDeg;
  for (int i = 0; i <= 400; ++i) {
    const double x = 0.2 + 0.8 * i / 400.0;           // r/R
    const double speed_ratio = kPi * x / J;           // omega r / V
    const double ap = 0.5 * (1.0 - std::sqrt(1.0 - 4.0 * a * (1.0 + a) / (speed_ratio * speed_ratio)));
    const double phi = std::atan((1.0 + a) / (speed_ratio * (1.0 - ap)));
    const double sigma = 4.0 * std::sin(phi) * std::sin(phi) * a / ((1.0 + a) * cl * std::cos(phi));
    const double chord = sigma * 2.0 * kPi * x * 1.0 / blades;  // R = 1 m
    p.stations.push_back({x, chord / p.diameter, (phi + 5.0 * kDeg) / kDeg, 0.12});
  }
  return p;
}

bem::LinearSection zero_drag_section() {
  bem::LinearSection::Parameters q;
  q.cl_alpha_per_rad = 2.0 * kPi;
  q.cl_max = 3.0;
  q.cl_min = -3.0;
  return bem::LinearSection(q);
}

}  // namespace

// Froude: T = 2 rho A V^2 a (1 + a) over the annulus area A = pi (R^2 - r_hub^2), and the ideal
// (axial) efficiency 1/(1 + a) bounds eta from above, the gap being the swirl loss (a' ~ 0.03 here).
TEST(MomentumInflow, ActuatorDiskLimitWithZeroDragAndNoTipLoss) {
  const double a = 0.1, J = 0.3, rpm = 600.0, rho = 1.225;
  const auto p = uniform_induction_blade(a, J, 2);
  const auto s = zero_drag_section();
  bem::AnalysisSettings set;
  set.tip_loss = false;
  set.elements = 400;
  const auto perf = bem::analyze(p, s, {J, rpm, rho}, set);
  const double V = J * (rpm / 60.0) * p.diameter;
  const double T_disk = 2.0 * rho * kPi * (1.0 - 0.04) * V * V * a * (1.0 + a);
  EXPECT_NEAR(perf.T / T_disk, 1.0, 2e-3);
  for (const auto& e : perf.elements) EXPECT_NEAR(e.a, a, 2e-3);
  EXPECT_LT(perf.eta, 1.0 / (1.0 + a));
  EXPECT_GT(perf.eta, 1.0 / (1.0 + a) - 0.03);
}

// With many blades Prandtl's factor tends to 1 and the tip-loss solution to the disk result.
TEST(MomentumInflow, ManyBladesRecoverTheActuatorDiskWithTipLossOn) {
  const double a = 0.1, J = 0.3, rpm = 600.0, rho = 1.225;
  const auto s = zero_drag_section();
  bem::AnalysisSettings set;
  set.elements = 400;
  const double V = J * (rpm / 60.0) * 2.0;
  const double T_disk = 2.0 * rho * kPi * 0.96 * V * V * a * (1.0 + a);
  const auto two = bem::analyze(uniform_induction_blade(a, J, 2), s, {J, rpm, rho}, set);
  const auto many = bem::analyze(uniform_induction_blade(a, J, 200), s, {J, rpm, rho}, set);
  EXPECT_LT(two.T / T_disk, 0.985);          // two blades lose 2.5 % at the tip (measured)
  EXPECT_NEAR(many.T / T_disk, 1.0, 5e-3);   // 200 blades: within 0.5 %
}

// Midpoint rule over equal annuli: the error falls like 1/n; measured on the example linear
// section and the proxy blade: 19 elements within 1 % of 4000, 200 within 0.1 %.
TEST(MomentumInflow, ConvergesWithElementCount) {
  const auto p = bem_test::proxy_propeller(2, 25.0);
  const auto s = bem_test::issue_linear_section();
  auto ct = [&](int n) {
    bem::AnalysisSettings set;
    set.elements = n;
    return bem::analyze(p, s, {0.8, 1000.0}, set);
  };
  const auto ref = ct(4000);
  const auto e19 = ct(19), e50 = ct(50), e200 = ct(200);
  EXPECT_NEAR(e19.CT / ref.CT, 1.0, 1e-2);
  EXPECT_NEAR(e19.CP / ref.CP, 1.0, 1e-2);
  EXPECT_LT(std::abs(e50.CT - ref.CT), std::abs(e19.CT - ref.CT));
  EXPECT_NEAR(e200.CT / ref.CT, 1.0, 1e-3);
  EXPECT_NEAR(e200.CP / ref.CP, 1.0, 1e-3);
}

// Ning's residual has a root at every element of an ordinary propeller over the whole J range,
// including the windmill state past zero thrust (no exception, finite loads).
TEST(MomentumInflow, SolvesEveryElementFromStaticToWindmilling) {
  const auto p = bem_test::proxy_propeller(2, 25.0);
  const auto s = bem_test::proxy_airfoil();
  bem::AnalysisSettings set;
  for (double J : {0.05, 0.2, 0.6, 1.0, 1.4, 1.8}) {
    const auto perf = bem::analyze(p, *s, {J, 1000.0}, set);
    EXPECT_TRUE(std::isfinite(perf.CT)) << J;
    if (J >= 1.4) {
      EXPECT_LT(perf.CT, 0.0) << "J = " << J;  // zero thrust near J = 1.28
    }
  }
}

TEST(MomentumInflow, TipLossReducesThrustNearTheTip) {
  const auto p = bem_test::proxy_propeller(2, 15.0);
  const auto s = bem_test::proxy_airfoil();
  bem::AnalysisSettings with, without;
  without.tip_loss = false;
  const auto a = bem::analyze(p, *s, {0.5, 1000.0}, with);
  const auto b = bem::analyze(p, *s, {0.5, 1000.0}, without);
  EXPECT_LT(a.CT, b.CT);
  EXPECT_LT(a.elements.back().F, 0.8);
  EXPECT_NEAR(a.elements.front().F, 1.0, 5e-3);
}
