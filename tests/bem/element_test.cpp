// One blade element at a known angle (textbook blade element forces), and the kinematic inflow
// (the paper's Eqs. (2)-(3)) against a direct quadrature done here.
#include <gtest/gtest.h>

#include <cmath>

#include "bem_test_support.hpp"

using bem_test::kDeg;

namespace {

// One element 0.8 R..R of a 2 m, 2-blade propeller: chord 0.1 m, beta 20 deg everywhere.
bem::Propeller annulus_blade() {
  bem::Propeller p;
  p.diameter = 2.0;
  p.blades = 2;
  p.hub_radius_over_R = 0.8;
  p.stations = {{0.8, 0.05, 20.0, 0.12}, {1.0, 0.05, 20.0, 0.12}};
  return p;
}

bem::LinearSection steep_section() {
  bem::LinearSection::Parameters q;
  q.cl_alpha_per_rad = 5.654867;
  q.alpha0_rad = -5.0 * kDeg;
  q.cl_max = 2.0;
  q.cl_min = -2.0;
  q.cd0 = 0.008;
  q.cl_at_cd0 = 0.3;
  q.cd2 = 0.01;
  q.cm = -0.05;
  return bem::LinearSection(q);
}

}  // namespace

// Hand calculation (r = 0.9 m, n = 10 rev/s, J = 0.5 so V = 10 m/s): phi = atan(V / 2 pi r n)
// = 10.0284 deg, alpha = 9.9716 deg, cl = 1.477634, cd = 0.021868, W^2 = V^2 + (2 pi r n)^2,
// dT/dr = q c (cl cos phi - cd sin phi) = 293.134 N/m, dQ/dr = q c (cl sin phi + cd cos phi) r
// = 50.6908 N, normal force 294.719 N/m, chordwise -47.331 N/m, x_cp = 0.25 + 0.05/cn = 0.284268.
TEST(BladeElement, KinematicOneElementGivesTheTextbookForces) {
  const auto p = annulus_blade();
  const auto s = steep_section();
  bem::AnalysisSettings set;
  set.inflow = bem::Inflow::kinematic;
  set.elements = 1;
  const auto perf = bem::analyze(p, s, {0.5, 600.0}, set);
  ASSERT_EQ(perf.elements.size(), 1u);
  const auto& e = perf.elements[0];
  EXPECT_NEAR(e.phi / kDeg, 10.028440, 1e-5);
  EXPECT_NEAR(e.alpha / kDeg, 9.971560, 1e-5);
  EXPECT_NEAR(e.cl, 1.477634, 1e-6);
  EXPECT_NEAR(e.cd, 0.021868, 1e-6);
  EXPECT_NEAR(e.dT_dr, 293.1340, 1e-3);
  EXPECT_NEAR(e.dQ_dr, 50.69080, 1e-4);
  EXPECT_NEAR(e.normal_force, 294.7195, 1e-3);
  EXPECT_NEAR(e.chordwise_force, -47.3313, 1e-3);
  EXPECT_NEAR(e.x_cp_over_c, 0.284268, 1e-6);
  EXPECT_NEAR(perf.CT, 0.0598233, 1e-7);
  EXPECT_NEAR(perf.CP, 0.0325000, 1e-7);
  EXPECT_NEAR(perf.eta, 0.5 * perf.CT / perf.CP, 1e-12);
}

// C_T and C_P of the kinematic model equal the integral of the blade element forces, here a
// 2000-point composite Simpson rule of the same integrand written out independently.
TEST(KinematicInflow, CoefficientsMatchADirectQuadrature) {
  const auto p = bem_test::proxy_propeller(2, 15.0);
  const auto s = bem_test::issue_linear_section();
  const double J = 0.5, rpm = 1000.0, rho = 1.225, n = rpm / 60.0, D = p.diameter, R = 0.5 * D;
  const double V = J * n * D, omega = 2.0 * std::numbers::pi * n;
  auto integrand = [&](double r, bool torque) {
    const double x = r / R, c = p.chord_over_D(x) * D, beta = p.beta_deg(x) * kDeg;
    const double phi = std::atan2(V, omega * r);
    const auto k = s.evaluate(beta - phi, p.t_over_c(x), 1e6);
    const double q = 0.5 * rho * (V * V + omega * omega * r * r) * c;
    return torque ? q * (k.cl * std::sin(phi) + k.cd * std::cos(phi)) * r
                  : q * (k.cl * std::cos(phi) - k.cd * std::sin(phi));
  };
  const int m = 2000;
  const double a = 0.2 * R, h = (R - a) / m;
  double T = 0.0, Q = 0.0;
  for (int i = 0; i <= m; ++i) {
    const double w = (i == 0 || i == m) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    T += w * integrand(a + i * h, false);
    Q += w * integrand(a + i * h, true);
  }
  T *= p.blades * h / 3.0;
  Q *= p.blades * h / 3.0;
  const double CT = T / (rho * n * n * D * D * D * D), CP = omega * Q / (rho * n * n * n * std::pow(D, 5));
  bem::AnalysisSettings set;
  set.inflow = bem::Inflow::kinematic;
  set.elements = 2000;
  const auto perf = bem::analyze(p, s, {J, rpm, rho}, set);
  EXPECT_NEAR(perf.CT / CT, 1.0, 2e-5);
  EXPECT_NEAR(perf.CP / CP, 1.0, 2e-5);
}

TEST(Performance, EfficiencyIsNotMeaningfulWithoutThrust) {
  const auto p = annulus_blade();
  const auto s = steep_section();
  bem::AnalysisSettings set;
  set.inflow = bem::Inflow::kinematic;
  // J = 4: phi = atan(4 / (pi 0.9)) = 54.7 deg > beta + 5 deg: negative lift, negative thrust.
  const auto perf = bem::analyze(p, s, {4.0, 600.0}, set);
  EXPECT_LT(perf.T, 0.0);
  EXPECT_FALSE(perf.eta_meaningful);
}

TEST(Performance, ElasticTwistAddsToBetaAndAlpha) {
  const auto p = annulus_blade();
  const auto s = steep_section();
  bem::AnalysisSettings set;
  set.inflow = bem::Inflow::kinematic;
  set.elements = 1;
  const double twist[] = {1.0 * kDeg};
  const auto perf = bem::analyze(p, s, {0.5, 600.0}, set, twist);
  EXPECT_NEAR(perf.elements[0].alpha / kDeg, 10.971560, 1e-5);
  EXPECT_NEAR(perf.elements[0].beta / kDeg, 21.0, 1e-12);
}
