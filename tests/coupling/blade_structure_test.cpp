// The plate model of the blade: load transfer (resultant and moment about the pitch axis exact),
// the sign of the elastic twist (nose-up positive), the torsion of a uniform strip against
// Saint-Venant, and the sign of the bending-twisting coupling with the ply angle.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coupling_test_case.hpp"
#include "propopt/coupling/blade_structure.hpp"
#include "propopt/coupling/case.hpp"

namespace propopt {
namespace {

// A rectangular blade: constant chord and thickness ratio, hub at 0.2 R.
bem::Propeller strip(double diameter, double chord_over_D, double t_over_c) {
  bem::Propeller p;
  p.diameter = diameter;
  p.blades = 2;
  p.hub_radius_over_R = 0.2;
  p.stations = {{0.2, chord_over_D, 20.0, t_over_c}, {1.0, chord_over_D, 20.0, t_over_c}};
  return p;
}

StructureSettings uniform_strip_settings() {
  StructureSettings s;
  s.chordwise_thickness = ChordwiseThickness::uniform;
  s.pitch_axis_over_c = 0.5;
  return s;
}

TEST(BladeStructure, SectionLoadOfTheCentreOfPressureAheadOfThePitchAxisIsNoseUp) {
  bem::ElementLoads e{};
  e.dr = 0.1;
  e.chord = 0.2;
  e.normal_force = 500.0;  // N/m
  e.x_cp_over_c = 0.25;
  const SectionLoad l = section_load(e, 0.30);
  EXPECT_DOUBLE_EQ(l.force_N, 50.0);
  EXPECT_NEAR(l.moment_Nm, 50.0 * 0.05 * 0.2, 1e-14);  // F (a - x_cp) c
}

TEST(BladeStructure, ChordwiseThicknessShapesPeakWhereTheirDefinitionsSay) {
  EXPECT_NEAR(chordwise_thickness_fraction(ChordwiseThickness::naca4, 0.3), 1.0, 2e-3);  // NACA 4-digit: max t at 30 %
  EXPECT_NEAR(chordwise_thickness_fraction(ChordwiseThickness::naca4, 1.0), 0.021, 1e-3);  // open trailing edge 0.21 % c
  EXPECT_DOUBLE_EQ(chordwise_thickness_fraction(ChordwiseThickness::parabolic, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(chordwise_thickness_fraction(ChordwiseThickness::uniform, 0.9), 1.0);
}

TEST(BladeStructure, LoadTransferReproducesEachSectionsForceAndPitchAxisMomentExactly) {
  const Case c = coupling_test::default_case();
  const BladeGeometry blade(c.propeller, c.structure, 19);
  ASSERT_EQ(blade.blade_elements(), 19);
  for (int e = 0; e < 19; ++e) {
    std::vector<SectionLoad> loads(19);
    loads[static_cast<std::size_t>(e)] = {100.0 + e, 3.0 - 0.5 * e};  // moments of both signs
    const SectionLoad got = blade.resultant(blade.nodal_loads(loads));
    EXPECT_NEAR(got.force_N, 100.0 + e, 1e-11 * (100.0 + e)) << "element " << e;
    EXPECT_NEAR(got.moment_Nm, 3.0 - 0.5 * e, 1e-11 * 100.0) << "element " << e;
  }
}

TEST(BladeStructure, UniformStripTwistsAsSaintVenantTorsion) {
  // theta(x) = T x / (G J), J = c t^3 / 3 (1 - 0.630 t / c) (Roark, thin rectangle), under a tip
  // torque T; the clamped root restrains warping only within about a chord of the root.
  const double D = 3.0, c = 0.15, t = 0.0075;  // c/t = 20, span 1.2 m = 8 chords
  const BladeGeometry blade(strip(D, c / D, t / c), uniform_strip_settings(), 19);
  const double E = 70e9, nu = 0.3, G = E / (2 * (1 + nu));
  const fem::PlateModel plate =
      blade.assembler().model(fem::Material::isotropic(E, nu), fem::Layup::single_layer(), fem::Boundary::clamped_root);
  std::vector<SectionLoad> loads(19);
  const double T = 10.0;  // N m, nose-up
  loads.back().moment_Nm = T;
  const auto state = blade.elastic_state(plate.solve(blade.nodal_loads(loads)), TwistMeasure::chord_slope);
  const double J = c * t * t * t / 3.0 * (1.0 - 0.630 * t / c);
  const double x = blade.radius_m()[15] - 0.3;  // element 15, well away from root and tip
  EXPECT_NEAR(state.twist_rad[15], T * x / (G * J), 0.05 * T * x / (G * J));
  EXPECT_GT(state.twist_rad[18], state.twist_rad[15]);  // grows toward the tip
  // A pure torque does not bend the strip: deflection at the pitch (centre) axis ~ 0.
  EXPECT_LT(std::abs(state.deflection_m[15]), 1e-3 * std::abs(state.twist_rad[15]) * c);
  // The normal's rotation reads the same twist where shear strain is negligible.
  const auto rot = blade.elastic_state(plate.solve(blade.nodal_loads(loads)), TwistMeasure::mean_rotation);
  EXPECT_NEAR(rot.twist_rad[15], state.twist_rad[15], 0.02 * state.twist_rad[15]);
}

TEST(BladeStructure, LoadAheadOfThePitchAxisTowardTheThrustSideTwistsNoseUp) {
  const Case c = coupling_test::default_case();
  const BladeGeometry blade(c.propeller, c.structure, 19);
  const fem::PlateModel plate = blade.assembler().model(c.metal.material(), fem::Layup::single_layer(),
                                                        fem::Boundary::clamped_root);
  std::vector<SectionLoad> loads(19);
  const double chord = c.propeller.chord_over_D(0.95) * c.propeller.diameter;
  loads[17] = {100.0, 100.0 * 0.2 * chord};  // 100 N at 0.2 c ahead of the pitch axis, toward +z
  const auto state = blade.elastic_state(plate.solve(blade.nodal_loads(loads)), TwistMeasure::chord_slope);
  EXPECT_GT(state.twist_rad[17], 0.0);       // nose-up
  EXPECT_GT(state.deflection_m[18], 0.0);    // toward the thrust side
  loads[17].moment_Nm = -loads[17].moment_Nm;  // behind the axis: nose-down
  EXPECT_LT(blade.elastic_state(plate.solve(blade.nodal_loads(loads)), TwistMeasure::chord_slope).twist_rad[17], 0.0);
}

// Tip twist of [0/90/theta]s under a thrust-like load through the pitch axis, minus the same with
// D16 = D26 = 0: the bending-twisting coupling part.
double coupling_tip_twist(const Case& c, const BladeGeometry& blade, double theta) {
  const fem::Layup layup{{0, 90, theta, theta, 90, 0}, {}};
  std::vector<SectionLoad> loads(19);
  for (int e = 0; e < 19; ++e) loads[static_cast<std::size_t>(e)].force_N = 20.0 * (e + 1);  // grows outward
  fem::PlateSettings zero;
  zero.zero_bending_twisting_coupling = true;
  const auto twist = [&](const fem::PlateSettings& s) {
    const auto plate = blade.assembler().model(c.material, layup, fem::Boundary::clamped_root, s);
    return blade.elastic_state(plate.solve(blade.nodal_loads(loads)), TwistMeasure::chord_slope).twist_rad.back();
  };
  return twist({}) - twist(zero);
}

TEST(BladeStructure, CouplingTwistChangesSignWithThetaAndVanishesAtZeroAndNinety) {
  // Plies at +theta from the span toward the leading edge wash out (nose-down) under upward
  // bending; -theta washes in. The sign the paper's Table 1 implies (max C_T at theta < 0).
  const Case c = coupling_test::default_case();
  const BladeGeometry blade(c.propeller, c.structure, 19);
  const double plus = coupling_tip_twist(c, blade, 30.0), minus = coupling_tip_twist(c, blade, -30.0);
  EXPECT_LT(plus, 0.0);
  EXPECT_GT(minus, 0.0);
  EXPECT_NEAR(-plus / minus, 1.0, 0.25);  // opposite to first order in D16, D26
  EXPECT_NEAR(coupling_tip_twist(c, blade, 0.0), 0.0, 1e-6 * std::abs(plus));
  EXPECT_NEAR(coupling_tip_twist(c, blade, 90.0), 0.0, 1e-6 * std::abs(plus));
}

}  // namespace
}  // namespace propopt
