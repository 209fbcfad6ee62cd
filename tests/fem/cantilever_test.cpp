// Cantilever strips clamped at x = 0 (u = v = w = phi_x = phi_y = 0 along the root) with a tip
// line load: isotropic beam theory (Timoshenko beam with shear correction 5/6), a tapered strip
// against the integrated beam formula, and the bending-twisting coupling of [0/90/theta]s
// carbon/epoxy strips (tip twist (w(L, B) - w(L, 0)) / B).
#include <gtest/gtest.h>

#include "fem_test_support.hpp"

namespace {

constexpr double kL = 1.0, kB = 0.1;

struct TipResult {
  double w_mid, twist;
};

TipResult tip_response(const fem::Material& m, const fem::Layup& layup, double h_root, double h_tip, double force,
                       int span = 40, int chord = 4, const fem::PlateSettings& settings = {}) {
  auto mesh = fem::rectangle_mesh(kL, kB, span, chord);
  mesh.set_linear_thickness_along_x(h_root, h_tip);
  const fem::PlateModel model(mesh, m, layup, fem::Boundary::clamped_root, settings);
  const auto u = model.solve(model.tip_line_load(force));
  return {model.w_at(u, kL, kB / 2), (model.w_at(u, kL, kB) - model.w_at(u, kL, 0.0)) / kB};
}

// nu = 0 removes the plate/beam ambiguity: w = F L^3/(3 E I) + F L/(K G B h).
TEST(CantileverStrip, IsotropicTipDeflectionMatchesTimoshenkoBeam) {
  const double E = 70e9, h = 0.004, F = 1.0;
  const double I = kB * h * h * h / 12.0, G = E / 2.0;
  const double beam = F * kL * kL * kL / (3.0 * E * I) + F * kL / (5.0 / 6.0 * G * kB * h);
  const auto r = tip_response(fem::Material::isotropic(E, 0.0), fem::Layup::single_layer(), h, h, F);
  EXPECT_NEAR(r.w_mid / beam, 1.0, 0.005);
  EXPECT_NEAR(r.twist, 0.0, 1e-9 * beam / kB);
}

// nu = 0.3: the narrow strip lies between the beam (E) and cylindrical-bending plate
// (E/(1 - nu^2)) limits, close to the beam.
TEST(CantileverStrip, IsotropicStripLiesBetweenBeamAndPlateLimits) {
  const double E = 70e9, nu = 0.3, h = 0.004, F = 1.0;
  const double beam = F * kL * kL * kL / (3.0 * E * kB * h * h * h / 12.0);
  const auto r = tip_response(fem::Material::isotropic(E, nu), fem::Layup::single_layer(), h, h, F);
  EXPECT_LT(r.w_mid, beam * 1.001);
  EXPECT_GT(r.w_mid, beam * (1.0 - nu * nu));
}

// Linear taper h(x) = h0 + (h1 - h0) x/L, nu = 0: w = int_0^L F (L - x)^2 / (E I(x)) dx plus the
// shear term int F/(K G B h(x)) dx (Simpson's rule with 2000 intervals).
TEST(CantileverStrip, TaperedStripMatchesIntegratedBeamFormula) {
  const double E = 70e9, G = E / 2.0, h0 = 0.006, h1 = 0.002, F = 1.0;
  const int n = 2000;
  double w = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double x = kL * k / n, h = h0 + (h1 - h0) * x / kL;
    const double f = F * (kL - x) * (kL - x) / (E * kB * h * h * h / 12.0) + F / (5.0 / 6.0 * G * kB * h);
    w += f * (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0));
  }
  w *= kL / n / 3.0;
  const auto r = tip_response(fem::Material::isotropic(E, 0.0), fem::Layup::single_layer(), h0, h1, F);
  EXPECT_NEAR(r.w_mid / w, 1.0, 0.005);
}

// [0/90/theta]s, theta from -90 to 90 in 7.5-degree steps: no twist at 0 and 90, odd in theta
// (the sign changes with theta), the largest twist near 20-30 degrees.
TEST(CantileverStrip, BendingTwistingCouplingOfZeroNinetyThetaLaminate) {
  const auto m = fem_test::carbon_epoxy();
  const double h = 0.004, F = 1.0;
  auto twist = [&](double theta) {
    return tip_response(m, fem::Layup{{0, 90, theta, theta, 90, 0}, {}}, h, h, F, 20, 4).twist;
  };
  const double w0 = tip_response(m, fem::Layup{{0, 90, 0, 0, 90, 0}, {}}, h, h, F, 20, 4).w_mid;
  EXPECT_NEAR(twist(0.0), 0.0, 1e-9 * w0 / kB);
  EXPECT_NEAR(twist(90.0), 0.0, 1e-9 * w0 / kB);
  double best_theta = 0.0, best = 0.0;
  for (double theta = 7.5; theta < 90.0; theta += 7.5) {
    const double t = twist(theta), t_neg = twist(-theta);
    EXPECT_NEAR(t_neg, -t, 1e-6 * std::abs(t)) << theta;
    EXPECT_GT(std::abs(t), 0.0);
    if (std::abs(t) > std::abs(best)) { best = t; best_theta = theta; }
    // One sign from 7.5 to 75 degrees; near 90 (D26-dominated, 82.5 deg) the twist is tiny and
    // reverses (6e-6 against 8.7e-4 rad at 30 deg in a run of this code).
    if (theta <= 75.0) {
      EXPECT_EQ(std::signbit(t), std::signbit(twist(7.5))) << theta;
    }
  }
  EXPECT_GE(best_theta, 15.0);
  EXPECT_LE(best_theta, 30.0);
}

// The tip line load is the total force, spread uniformly along x = L (consistent nodal forces).
TEST(CantileverStrip, TipLineLoadSumsToTheTotalForce) {
  auto mesh = fem::rectangle_mesh(kL, kB, 5, 4);
  mesh.set_uniform_thickness(0.004);
  const fem::PlateModel model(mesh, fem::Material::isotropic(70e9, 0.3), fem::Layup::single_layer(), fem::Boundary::clamped_root);
  const auto f = model.tip_line_load(12.5);
  EXPECT_NEAR(f.sum(), 12.5, 1e-12);
  // Corner : mid-side : shared corner nodes of one edge = 1/6 : 2/3 : 1/6 of the element's share.
  const double per_element = 12.5 / 4.0;
  EXPECT_NEAR(f(fem::dof_index(mesh.node_at(10, 0), fem::kW)), per_element / 6.0, 1e-12);
  EXPECT_NEAR(f(fem::dof_index(mesh.node_at(10, 1), fem::kW)), per_element * 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(f(fem::dof_index(mesh.node_at(10, 2), fem::kW)), per_element / 3.0, 1e-12);
}

}  // namespace

namespace {

// The mechanism study: with D16 = D26 = 0 the [0/90/22.5]s strip bends almost without twisting.
// What is left (2e-8 rad against 8.5e-4 rad in a run of this code) comes from the transverse
// shear coupling A45 of the 22.5-degree plies (G13 != G23), which the setting keeps.
TEST(CantileverStrip, ZeroBendingTwistingCouplingRemovesTheTwist) {
  fem::PlateSettings uncoupled;
  uncoupled.zero_bending_twisting_coupling = true;
  const fem::Layup layup{{0, 90, 22.5, 22.5, 90, 0}, {}};
  const auto coupled = tip_response(fem_test::carbon_epoxy(), layup, 0.004, 0.004, 1.0, 20, 4);
  const auto r = tip_response(fem_test::carbon_epoxy(), layup, 0.004, 0.004, 1.0, 20, 4, uncoupled);
  EXPECT_NEAR(coupled.twist, -8.4976e-4, 1e-3 * 8.5e-4);  // this code, 20 x 4 (80 x 16: -8.4956e-4)
  EXPECT_NEAR(r.twist, 0.0, 1e-4 * std::abs(coupled.twist));
}

// Tension prestress N_x stiffens the strip (geometric stiffness), compression softens it.
TEST(CantileverStrip, PrestressStiffensInTension) {
  fem::PlateSettings tension, compression;
  tension.prestress_nx = [](double, double) { return 1000.0; };
  compression.prestress_nx = [](double, double) { return -1.0; };
  const auto m = fem::Material::isotropic(70e9, 0.3);
  const double w0 = tip_response(m, fem::Layup::single_layer(), 0.004, 0.004, 1.0, 20, 2).w_mid;
  EXPECT_LT(tip_response(m, fem::Layup::single_layer(), 0.004, 0.004, 1.0, 20, 2, tension).w_mid, w0);
  EXPECT_GT(tip_response(m, fem::Layup::single_layer(), 0.004, 0.004, 1.0, 20, 2, compression).w_mid, w0);
}

// Ply stresses at the root of an isotropic strip: sigma_xx = M c / I at the surfaces, with
// M = F L at the clamped root (a 2 % margin for the root's local 3-D effects in the plate model).
TEST(CantileverStrip, RootBendingStressMatchesBeamTheory) {
  auto mesh = fem::rectangle_mesh(kL, kB, 40, 4);
  mesh.set_uniform_thickness(0.004);
  auto m = fem::Material::isotropic(70e9, 0.0);
  m.strengths = fem::Strengths{300e6, 300e6, 300e6, 300e6, 150e6};
  const fem::PlateModel model(mesh, m, fem::Layup::single_layer(), fem::Boundary::clamped_root);
  const auto u = model.solve(model.tip_line_load(10.0));
  // At x = L/2 (away from the root) the moment is F L/2: sigma = 6 M/(B h^2) at the faces.
  const auto states = model.ply_states_at(u, kL / 2, kB / 2);
  const double sigma = 6.0 * 10.0 * kL / 2 / (kB * 0.004 * 0.004);
  ASSERT_EQ(states.size(), 2u);
  EXPECT_NEAR(states[0].stress_xy(0) / sigma, 1.0, 0.02);   // bottom face in tension
  EXPECT_NEAR(states[1].stress_xy(0) / -sigma, 1.0, 0.02);  // top face in compression
  EXPECT_GT(model.max_tsai_wu(u), 0.0);
}

}  // namespace
