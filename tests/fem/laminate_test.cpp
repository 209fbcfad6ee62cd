// Laminate mechanics against hand calculations (Reddy 2004, eqs. 2.4.7, 2.4.9, 3.3.17) for the
// carbon/epoxy of the plate example (E11 153 GPa, E22 10.9 GPa, G12 5.9 GPa, nu12 0.3).
// Hand values: Q11 = E1/(1 - nu12 nu21) = 1.539873e11, Q22 = 1.097034e10, Q12 = 3.291102e9,
// Q66 = 5.9e9 Pa; h = 1 mm.
#include <gtest/gtest.h>

#include "fem_test_support.hpp"

namespace {

constexpr double kH = 1e-3;
constexpr double kQ11 = 1.539873e11, kQ22 = 1.097034e10, kQ12 = 3.291102e9, kQ66 = 5.9e9;

TEST(Laminate, ReducedStiffnessMatchesHandValues) {
  const auto Q = fem::reduced_stiffness(fem_test::carbon_epoxy());
  EXPECT_NEAR(Q(0, 0) / kQ11, 1.0, 1e-6);
  EXPECT_NEAR(Q(1, 1) / kQ22, 1.0, 1e-6);
  EXPECT_NEAR(Q(0, 1) / kQ12, 1.0, 1e-6);
  EXPECT_DOUBLE_EQ(Q(2, 2), kQ66);
}

// [0/90/90/0]: A11 = h (Q11 + Q22)/2, D11 = (7 Q11 + Q22) h^3/96, D22 = (Q11 + 7 Q22) h^3/96,
// D12 = Q12 h^3/12; symmetric, so B = 0; cross-ply, so A16 = D16 = D26 = 0.
TEST(Laminate, CrossPlyMatchesHandValues) {
  const auto s = fem::laminate_stiffness(fem_test::carbon_epoxy(), fem::Layup{{0, 90, 90, 0}, {}}, kH);
  EXPECT_NEAR(s.A(0, 0) / 8.247883e7, 1.0, 1e-6);
  EXPECT_NEAR(s.D(0, 0) / 1.134252e1, 1.0, 1e-6);
  EXPECT_NEAR(s.D(1, 1) / 2.403955e0, 1.0, 1e-6);
  EXPECT_NEAR(s.D(0, 1) / 2.742585e-1, 1.0, 1e-6);
  EXPECT_LT(s.B.norm(), 1e-9 * s.A.norm() * kH);
  EXPECT_LT(std::abs(s.D(0, 2)) + std::abs(s.D(1, 2)), 1e-12 * s.D(0, 0));
}

// Antisymmetric [45/-45]: A11 = h (Q11 + Q22 + 2 Q12 + 4 Q66)/4, A66 = h (Q11 + Q22 - 2 Q12)/4,
// A16 = 0, B16 = -h^2 (Q11 - Q22)/16 (the only non-zero B terms are B16 = B26), D16 = 0.
TEST(Laminate, AntisymmetricAnglePlyMatchesHandValues) {
  const auto s = fem::laminate_stiffness(fem_test::carbon_epoxy(), fem::Layup{{45, -45}, {}}, kH);
  EXPECT_NEAR(s.A(0, 0) / 4.878497e7, 1.0, 1e-6);
  EXPECT_NEAR(s.A(2, 2) / 3.959387e7, 1.0, 1e-6);
  EXPECT_NEAR(s.B(0, 2) / -8.938562e3, 1.0, 1e-6);
  EXPECT_NEAR(s.B(1, 2) / -8.938562e3, 1.0, 1e-6);
  EXPECT_NEAR(s.A(0, 2), 0.0, 1e-9 * s.A(0, 0));
  EXPECT_NEAR(s.D(0, 2), 0.0, 1e-9 * s.D(0, 0));
  EXPECT_NEAR(s.B(0, 0), 0.0, 1e-9 * std::abs(s.B(0, 2)));
}

// A single ply at +theta: Q16bar = (Q11 - Q12 - 2 Q66) s c^3 + (Q12 - Q22 + 2 Q66) s^3 c (Reddy 2.4.9),
// so D16 = h^3/12 Q16bar, positive for 0 < theta < 90 with this fibre-dominated material.
TEST(Laminate, OffAxisPlyGivesPositiveD16) {
  const double t = 30.0 * std::numbers::pi / 180.0, c = std::cos(t), s = std::sin(t);
  const double q16 = (kQ11 - kQ12 - 2 * kQ66) * s * c * c * c + (kQ12 - kQ22 + 2 * kQ66) * s * s * s * c;
  const auto st = fem::laminate_stiffness(fem_test::carbon_epoxy(), fem::Layup{{30}, {}}, kH);
  EXPECT_NEAR(st.D(0, 2) / (q16 * kH * kH * kH / 12.0), 1.0, 1e-6);
  EXPECT_GT(st.D(0, 2), 0.0);
  const auto neg = fem::laminate_stiffness(fem_test::carbon_epoxy(), fem::Layup{{-30}, {}}, kH);
  EXPECT_NEAR(neg.D(0, 2), -st.D(0, 2), 1e-9 * st.D(0, 0));
}

TEST(Laminate, BendingTwistingCouplingVanishesAtZeroAndNinety) {
  for (double theta : {0.0, 90.0}) {
    const auto s = fem::laminate_stiffness(fem_test::carbon_epoxy(), fem::Layup{{0, 90, theta, theta, 90, 0}, {}}, kH);
    EXPECT_NEAR(s.D(0, 2), 0.0, 1e-12 * s.D(0, 0)) << theta;
    EXPECT_NEAR(s.D(1, 2), 0.0, 1e-12 * s.D(0, 0)) << theta;
  }
}

TEST(Laminate, SymmetricStacksHaveNoCoupling) {
  for (double theta : {15.0, 22.5, 45.0, -60.0}) {
    const auto s = fem::laminate_stiffness(fem_test::carbon_epoxy(), fem::Layup{{0, 90, theta, theta, 90, 0}, {}}, kH);
    EXPECT_LT(s.B.cwiseAbs().maxCoeff(), 1e-9 * s.A.cwiseAbs().maxCoeff() * kH) << theta;
  }
}

// Transverse shear: As = K h [G23 c^2 + G13 s^2, (G13 - G23) c s; ., G13 c^2 + G23 s^2], K = 5/6.
TEST(Laminate, TransverseShearUsesG13AndG23) {
  const auto m = fem_test::carbon_epoxy();
  const auto s0 = fem::laminate_stiffness(m, fem::Layup{{0}, {}}, kH);
  EXPECT_NEAR(s0.As(0, 0), 5.0 / 6.0 * kH * m.G23, 1e-9 * m.G13 * kH);  // A44 (yz)
  EXPECT_NEAR(s0.As(1, 1), 5.0 / 6.0 * kH * m.G13, 1e-9 * m.G13 * kH);  // A55 (xz)
  const auto s90 = fem::laminate_stiffness(m, fem::Layup{{90}, {}}, kH, 1.0);
  EXPECT_NEAR(s90.As(0, 0), kH * m.G13, 1e-9 * m.G13 * kH);
  EXPECT_NEAR(s90.As(1, 1), kH * m.G23, 1e-9 * m.G13 * kH);
}

TEST(Laminate, IsotropicIsOneLayerWithPlateModulus) {
  // D = E h^3 / (12 (1 - nu^2)), D12 = nu D, D66 = (1 - nu) D / 2.
  const auto s = fem::laminate_stiffness(fem::Material::isotropic(70e9, 0.33), fem::Layup::single_layer(), 2e-3);
  const double D = 70e9 * 8e-9 / (12.0 * (1.0 - 0.33 * 0.33));
  EXPECT_NEAR(s.D(0, 0) / D, 1.0, 1e-12);
  EXPECT_NEAR(s.D(0, 1) / (0.33 * D), 1.0, 1e-12);
  EXPECT_NEAR(s.D(2, 2) / (0.335 * D), 1.0, 1e-12);
}

TEST(Laminate, ThicknessScalingOfUnitMatrices) {
  const auto m = fem_test::carbon_epoxy();
  const fem::Layup layup{{0, 90, 30, -30}, {0.1, 0.2, 0.3, 0.4}};
  const auto unit = fem::unit_laminate_stiffness(m, layup).at_thickness(3e-3);
  const auto direct = fem::laminate_stiffness(m, layup, 3e-3);
  EXPECT_LT((unit.A - direct.A).norm(), 1e-12 * direct.A.norm());
  EXPECT_LT((unit.B - direct.B).norm(), 1e-12 * direct.A.norm() * 3e-3);
  EXPECT_LT((unit.D - direct.D).norm(), 1e-12 * direct.D.norm());
}

// Tsai-Wu: uniaxial stress equal to Xt gives index F1 Xt + F11 Xt^2 = 1 - Xt/Xc + Xt/Xc = 1.
TEST(Laminate, TsaiWuIsOneAtTheUniaxialStrengths) {
  const fem::Strengths s{1500e6, 1200e6, 50e6, 250e6, 70e6};
  EXPECT_NEAR(fem::tsai_wu_index(s, Eigen::Vector3d(1500e6, 0, 0)), 1.0, 1e-12);
  EXPECT_NEAR(fem::tsai_wu_index(s, Eigen::Vector3d(-1200e6, 0, 0)), 1.0, 1e-12);
  EXPECT_NEAR(fem::tsai_wu_index(s, Eigen::Vector3d(0, 50e6, 0)), 1.0, 1e-12);
  EXPECT_NEAR(fem::tsai_wu_index(s, Eigen::Vector3d(0, 0, 70e6)), 1.0, 1e-12);
}

// Ply stresses: a pure curvature kappa_xx on [0/90] gives sigma_11 = Q11 kappa z in the 0 ply
// and, in the 90 ply, sigma_22 = Q12... in material axes eps_22 = kappa z (fibres across x).
TEST(Laminate, PlyStressesFromCurvature) {
  auto m = fem_test::carbon_epoxy();
  m.strengths = fem::Strengths{1500e6, 1200e6, 50e6, 250e6, 70e6};
  fem::GeneralizedStrains e;
  e.curvature = Eigen::Vector3d(0.1, 0, 0);
  const auto states = fem::ply_states(m, fem::Layup{{0, 90}, {}}, kH, e);
  ASSERT_EQ(states.size(), 4u);
  EXPECT_NEAR(states[0].stress_12(0) / (kQ11 * 0.1 * -0.5 * kH), 1.0, 1e-6);  // bottom of the 0 ply
  EXPECT_NEAR(states[3].stress_12(1) / (kQ22 * 0.1 * 0.5 * kH), 1.0, 1e-6);   // top of the 90 ply
  EXPECT_NEAR(states[3].stress_xy(0) / (kQ22 * 0.1 * 0.5 * kH), 1.0, 1e-6);
  ASSERT_TRUE(states[0].tsai_wu.has_value());
}

TEST(Laminate, InvalidInputNamesTheField) {
  auto m = fem_test::carbon_epoxy();
  m.G23 = 0.0;
  try {
    m.validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("G23"), std::string::npos);
  }
  EXPECT_THROW((fem::Layup{{0, 90}, {0.5, 0.4}}.validate()), std::invalid_argument);
  EXPECT_THROW((fem::Layup{{}, {}}.validate()), std::invalid_argument);
}

}  // namespace
