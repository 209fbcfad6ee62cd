// Centrifugal stiffening of the coupled analysis (aeroelastic.centrifugal_stiffening): the spanwise
// prestress N_x = F(x) t(x, y) / A(x) (a uniform stress over the section) with F(x) the centrifugal force of the blade outboard of x, checked
// against hand computations of F = integral rho A(r) omega^2 r dr, and its effect on the default case.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "coupling_test_case.hpp"
#include "fem/modal.hpp"
#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/coupling/blade_structure.hpp"
#include "propopt/coupling/case_settings.hpp"

namespace propopt {
namespace {

using coupling_test::edited;  // the default case with typed edits

constexpr double kOmega1000 = 2.0 * std::numbers::pi * 1000.0 / 60.0;  // rad/s

Case stiffened(double rpm) { return edited({{"aeroelastic.centrifugal_stiffening", true}, {"operating.rpm", rpm}}); }

std::vector<double> stack(double theta) { return {0, 90, theta, theta, 90, 0}; }

// Gauss-Legendre, 5 points on [-1, 1]: exact to degree 9, far above the integrands here.
constexpr std::array<double, 5> kGx{-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kGw{0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                                    0.2369268850561891};

TEST(CentrifugalStiffening, ConstantSectionBladeRootForceIsRhoAOmegaSquaredTimesHalfRSquaredMinusHubSquared) {
  // Hand computation: chord 0.2 m, t/c 0.1, uniform thickness: A = 0.02 * 0.2 = 0.004 m^2, so
  // F(r) = rho A omega^2 (R^2 - r^2) / 2; R = 1 m, hub 0.2 m, rho 1550, 1000 rpm: F(root) = 32 635.5 N.
  bem::Propeller p;
  p.diameter = 2.0;
  p.blades = 2;
  p.hub_radius_over_R = 0.2;
  p.stations = {{0.2, 0.1, 20.0, 0.1}, {1.0, 0.1, 20.0, 0.1}};
  StructureSettings s;
  s.chordwise_thickness = ChordwiseThickness::uniform;
  const BladeGeometry g(p, s, 19);
  const double rho = 1550.0, A = 0.004;
  auto hand = [&](double r) { return rho * A * kOmega1000 * kOmega1000 * (1.0 - r * r) / 2.0; };
  EXPECT_NEAR(g.section_area(0.3), A, 1e-15);
  EXPECT_NEAR(g.centrifugal_force(0.0, rho, kOmega1000), hand(0.2), 1e-6 * hand(0.2));
  EXPECT_NEAR(hand(0.2), 32635.5, 0.1);
  for (const double r : {0.37, 0.5, 0.71, 0.95})  // inside elements, off the nodes
    EXPECT_NEAR(g.centrifugal_force(r - 0.2, rho, kOmega1000), hand(r), 1e-6 * hand(0.2)) << "r = " << r;
  EXPECT_EQ(g.centrifugal_force(0.8, rho, kOmega1000), 0.0);  // nothing outboard of the tip
  // Uniform thickness: the uniform stress F / A is F / c per unit chord width, N_x c = F.
  const auto nx = centrifugal_prestress(std::make_shared<const BladeGeometry>(p, s, 19), rho, kOmega1000);
  EXPECT_NEAR(nx(0.0, 0.05) * 0.2, hand(0.2), 1e-6 * hand(0.2));
}

TEST(CentrifugalStiffening, DefaultBladeRootResultantEqualsTheIntegralOfRhoAOmegaSquaredR) {
  // Default case (proxy Navy 5868-9, NACA 4-digit thickness across the chord, carbon/epoxy
  // 1550 kg/m^3, 1000 rpm). Hand computation independent of the coupling code's quadrature:
  // A(x) from fem's own thickness_at(x, y), 5-point Gauss across every chord element, and
  // integral rho A omega^2 (r_hub + x) dx with 5-point Gauss along every span element.
  const Case c = coupling_test::default_case();
  auto g = std::make_shared<const BladeGeometry>(c.propeller, c.structure, c.analysis.elements);
  const fem::PlateModel plate = g->factor(c.material, fem::Layup{stack(0.0), {}}, c.structure.plate);
  const fem::Mesh& mesh = g->mesh();
  const int nj = 2 * mesh.chord_elements + 1;
  auto edge_y = [&](double x, int j) {  // the straight edge j = 0 (TE) or nj - 1 (LE) at x
    for (int i = 0; i + 2 < 2 * mesh.span_elements + 1; i += 2) {
      const auto& a = mesh.nodes[mesh.node_at(i, j)];
      const auto& b = mesh.nodes[mesh.node_at(i + 2, j)];
      if (x <= b.x()) return a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
    }
    return mesh.nodes[mesh.node_at(2 * mesh.span_elements, j)].y();
  };
  auto area = [&](double x) {
    const double y0 = edge_y(x, 0), y1 = edge_y(x, nj - 1), h = (y1 - y0) / mesh.chord_elements;
    double sum = 0;
    for (int m = 0; m < mesh.chord_elements; ++m)
      for (std::size_t k = 0; k < 5; ++k) sum += 0.5 * h * kGw[k] * plate.thickness_at(x, y0 + h * (m + 0.5 + 0.5 * kGx[k]));
    return sum;
  };
  double moment = 0;
  for (int i = 0; i + 2 < 2 * mesh.span_elements + 1; i += 2) {
    const double xa = mesh.nodes[mesh.node_at(i, 0)].x(), xb = mesh.nodes[mesh.node_at(i + 2, 0)].x();
    for (std::size_t k = 0; k < 5; ++k) {
      const double x = 0.5 * (xa + xb) + 0.5 * (xb - xa) * kGx[k];
      moment += 0.5 * (xb - xa) * kGw[k] * area(x) * (g->hub_radius() + x);
    }
  }
  const double hand = c.material_density * kOmega1000 * kOmega1000 * moment;
  EXPECT_EQ(c.material_density, 1550.0);
  EXPECT_NEAR(g->hub_radius(), 0.2 * 1.524, 1e-12);  // x = 0 is the hub radius 0.2 R
  // The resultant of the prestress across the root chord, integral N_x(0, y) dy (5-point Gauss per
  // chord element, exact for the quadratic thickness), is the whole blade's pull.
  const auto nx = centrifugal_prestress(g, c.material_density, kOmega1000);
  const double y0 = edge_y(0.0, 0), h0 = (edge_y(0.0, nj - 1) - y0) / mesh.chord_elements;
  double pull = 0;
  for (int m = 0; m < mesh.chord_elements; ++m)
    for (std::size_t k = 0; k < 5; ++k) pull += 0.5 * h0 * kGw[k] * nx(0.0, y0 + h0 * (m + 0.5 + 0.5 * kGx[k]));
  EXPECT_NEAR(pull, hand, 1e-6 * hand);
  // A uniform stress F / A: N_x / t is the same at every point of the section.
  const double sigma = nx(0.0, y0 + 0.3 * h0) / plate.thickness_at(0.0, y0 + 0.3 * h0);
  EXPECT_NEAR(nx(0.0, y0 + 2.7 * h0) / plate.thickness_at(0.0, y0 + 2.7 * h0), sigma, 1e-9 * sigma);
  EXPECT_NEAR(g->centrifugal_force(0.0, c.material_density, kOmega1000), hand, 1e-6 * hand);
  EXPECT_GT(hand, 1.0e4);  // N: tens of kN for a 1.2 m carbon blade at 1000 rpm
}

TEST(CentrifugalStiffening, TensionStiffensBendingAndTorsionOfTheBlade) {
  // The plate of [0/90/-22.5]s under a pure moment (1 N m about the pitch axis per element) and a
  // pure force (10 N per element at the pitch axis), with and without the tension of 1000 rpm
  // (a uniform stress F / A over each section). Measured: pure-moment tip twist -1.5 %,
  // pure-force deflection 1.983e-3 -> 1.524e-3 m (-23 %).
  const Case c = coupling_test::default_case();
  auto g = std::make_shared<const BladeGeometry>(c.propeller, c.structure, c.analysis.elements);
  const fem::Layup layup{stack(-22.5), {}};
  auto respond = [&](bool tension, SectionLoad load) {
    fem::PlateSettings s = c.structure.plate;
    if (tension) s.prestress_nx = centrifugal_prestress(g, c.material_density, kOmega1000);
    const BladeStructure blade(g, g->factor(c.material, layup, s), TwistMeasure::chord_slope, {});
    return blade.respond(std::vector<SectionLoad>(19, load));
  };
  const auto torque_off = respond(false, {0.0, 1.0}), torque_on = respond(true, {0.0, 1.0});
  EXPECT_LT(torque_on.twist_rad.back(), torque_off.twist_rad.back());
  EXPECT_NEAR(torque_on.twist_rad.back() / torque_off.twist_rad.back(), 0.985, 0.003);
  const auto force_off = respond(false, {10.0, 0.0}), force_on = respond(true, {10.0, 0.0});
  EXPECT_NEAR(force_on.deflection_m.back() / force_off.deflection_m.back(), 0.769, 0.005);
}

TEST(CentrifugalStiffening, StiffenedBladeDeflectsLessAtTheDefaultOperatingPointAndStillConverges) {
  // [0/90/-22.5]s, J = 0.5, beta75 = 15. The tension stiffens bending, so the deflection and the
  // bending-twisting coupling's share of the tip twist drop; but the TOTAL tip twist grows
  // (measured 0.439 -> 0.454 deg at 1000 rpm, 0.770 -> 0.807 deg at 1300 rpm, with the tension
  // carried as a uniform stress F / A): the tension's geometric stiffness resists the chordwise
  // load distribution less than the spanwise bending, so the offset part of the twist grows
  // slightly. See reference/ASSUMPTIONS.md.
  for (const double rpm : {1000.0, 1300.0}) {
    const CoupledAnalysis plain(edited({{"operating.rpm", rpm}}));
    const CoupledAnalysis tense(stiffened(rpm));
    const auto off = plain.run(stack(-22.5), {0.5, 15.0}), on = tense.run(stack(-22.5), {0.5, 15.0});
    const auto off0 = plain.run(stack(-22.5), {0.5, 15.0}, RunOptions{true});
    const auto on0 = tense.run(stack(-22.5), {0.5, 15.0}, RunOptions{true});
    EXPECT_TRUE(on.converged);
    EXPECT_LT(on.passes, 10);
    EXPECT_LT(std::abs(on.tip_deflection_m), 0.8 * std::abs(off.tip_deflection_m)) << rpm << " rpm";
    // Coupling share = twist - twist with D16 = D26 = 0 (measured 0.104 -> 0.079 deg at 1000 rpm).
    EXPECT_LT(on.tip_twist_deg - on0.tip_twist_deg, off.tip_twist_deg - off0.tip_twist_deg) << rpm << " rpm";
    EXPECT_GT(on.tip_twist_deg, off.tip_twist_deg) << rpm << " rpm";
  }
}

TEST(CentrifugalStiffening, TrueIsAcceptedAndFalseLeavesTheAnalysisUnchanged) {
  EXPECT_NO_THROW(stiffened(1000.0));
  const CoupledAnalysis with(stiffened(1000.0));
  EXPECT_TRUE(static_cast<bool>(with.structure(stack(-22.5))->plate().settings().prestress_nx));
  EXPECT_TRUE(static_cast<bool>(with.metal_structure()->plate().settings().prestress_nx));

  const CoupledAnalysis absent(coupling_test::default_case());
  const CoupledAnalysis off(edited({{"aeroelastic.centrifugal_stiffening", false}}));
  EXPECT_FALSE(static_cast<bool>(off.structure(stack(-22.5))->plate().settings().prestress_nx));
  const auto a = absent.run(stack(-22.5), {0.5, 15.0});
  const auto b = off.run(stack(-22.5), {0.5, 15.0});
  EXPECT_EQ(a.CT, b.CT);
  EXPECT_EQ(a.tip_twist_deg, b.tip_twist_deg);
  // The values of the build before stiffening was wired (propopt analyze --values -22.5 --J 0.5
  // --beta75 15, 1000 rpm): C_T 0.05372766374686763, tip twist 0.43883634395891313 deg.
  EXPECT_NEAR(b.CT, 0.05372766374686763, 1e-12);
  EXPECT_NEAR(b.tip_twist_deg, 0.43883634395891313, 1e-10);
}

}  // namespace
}  // namespace propopt

namespace propopt {
namespace {

// The rotating blade (default case, [0/90/22.5]s carbon/epoxy at 1550 kg/m^3): the centrifugal
// tension raises its flapwise bending and torsion frequencies up to 2000 rpm, and as Southwell's
// rule omega^2 = omega_0^2 + K Omega^2 says, the rise of omega^2 grows with Omega^2: K > 0, and K
// from 300 rpm and from 600 rpm agree within 2 % (the rule is exact to first order in Omega^2; at
// higher speed the mode shapes change and K drifts, by 12 % for the torsion mode between 1000 and
// 2000 rpm). Modes are
// matched by kind (the second bending mode crosses the unstiffened in-plane mode near 138 Hz: the
// prestress acts on w only, ASSUMPTIONS.md).
TEST(CentrifugalStiffening, RotatingBladeFrequenciesRiseAsSouthwellsRulePredicts) {
  const Case c = coupling_test::default_case();
  auto g = std::make_shared<const BladeGeometry>(c.propeller, c.structure, c.analysis.elements);
  const fem::Layup layup{stack(22.5), {}};
  auto modes = [&](double rpm) {
    fem::PlateSettings settings = c.structure.plate;
    if (rpm > 0.0) settings.prestress_nx = centrifugal_prestress(g, c.material_density, 2.0 * std::numbers::pi * rpm / 60.0);
    fem::ModalSettings ms;
    ms.modes = 5;
    return fem::natural_modes(g->mesh(), c.material, layup, fem::PlyDensities::uniform(c.material_density),
                              fem::Boundary::clamped_root, settings, ms);
  };
  auto omega_of = [](const std::vector<fem::NaturalMode>& m, fem::ModeKind kind, int nodal_points) {
    for (const auto& mode : m)
      if (mode.classification.kind == kind && mode.classification.spanwise_nodal_points == nodal_points) return mode.omega;
    ADD_FAILURE() << fem::to_string(kind) << " mode with " << nodal_points << " nodal points not found";
    return std::nan("");
  };
  const auto still = modes(0.0), at300 = modes(300.0), at600 = modes(600.0), at2000 = modes(2000.0);
  const double slow = 2.0 * std::numbers::pi * 300.0 / 60.0;
  const std::pair<fem::ModeKind, int> tracked[] = {
      {fem::ModeKind::bending, 0}, {fem::ModeKind::bending, 1}, {fem::ModeKind::torsion, 0}};
  for (const auto& [kind, nodal_points] : tracked) {
    const double w0 = omega_of(still, kind, nodal_points), w1 = omega_of(at300, kind, nodal_points),
                 w2 = omega_of(at600, kind, nodal_points), w3 = omega_of(at2000, kind, nodal_points);
    EXPECT_GT(w1, w0) << fem::to_string(kind) << " " << nodal_points;
    EXPECT_GT(w2, w1) << fem::to_string(kind) << " " << nodal_points;
    EXPECT_GT(w3, w2) << fem::to_string(kind) << " " << nodal_points;
    const double K1 = (w1 * w1 - w0 * w0) / (slow * slow);
    const double K2 = (w2 * w2 - w0 * w0) / (4.0 * slow * slow);
    std::printf("  blade %s (%d nodal points): f0 %.2f Hz, 300 rpm %.2f Hz, 600 rpm %.2f Hz, 2000 rpm %.2f Hz, "
                "Southwell K %.4f / %.4f\n", fem::to_string(kind), nodal_points, w0 / (2.0 * std::numbers::pi),
                w1 / (2.0 * std::numbers::pi), w2 / (2.0 * std::numbers::pi), w3 / (2.0 * std::numbers::pi), K1, K2);
    EXPECT_GT(K1, 0.0);
    EXPECT_NEAR(K2 / K1, 1.0, 0.02) << fem::to_string(kind) << " " << nodal_points;
  }
}

}  // namespace
}  // namespace propopt
