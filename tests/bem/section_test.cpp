// Section models: the "linear" model's formulas, table interpolation, the rules past the table.
#include <gtest/gtest.h>

#include <cmath>

#include "bem_test_support.hpp"

using bem_test::kDeg;

// Linear model: cl = a (alpha - alpha0), cd = cd0 + cd2 (cl - cl0)^2 (bem/section.hpp).
TEST(LinearSection, IssueExampleAtFiveDegreesGivesThinAirfoilLiftAndParabolicDrag) {
  const auto s = bem_test::issue_linear_section();
  const auto c = s.evaluate(5.0 * kDeg, 0.12, 1e6);
  const double cl = 5.654867 * 10.0 * kDeg;  // 0.98696
  EXPECT_NEAR(c.cl, cl, 1e-12);
  EXPECT_NEAR(c.cd, 0.008 + 0.01 * (cl - 0.3) * (cl - 0.3), 1e-12);
  EXPECT_NEAR(c.cl, 0.986960, 1e-6);
}

TEST(LinearSection, ClipsAtClMaxAndClMinAndDragUsesTheClippedLift) {
  const auto s = bem_test::issue_linear_section();
  EXPECT_DOUBLE_EQ(s.evaluate(30.0 * kDeg, 0.1, 1e6).cl, 1.2);
  EXPECT_DOUBLE_EQ(s.evaluate(-40.0 * kDeg, 0.1, 1e6).cl, -1.2);
  EXPECT_NEAR(s.evaluate(30.0 * kDeg, 0.1, 1e6).cd, 0.008 + 0.01 * 0.81, 1e-12);
}

TEST(LinearSection, RejectsANonPositiveLiftSlopeNamingTheField) {
  bem::LinearSection::Parameters p;
  p.cl_alpha_per_rad = -1.0;
  try {
    bem::LinearSection s(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cl_alpha_per_rad"), std::string::npos);
  }
}

namespace {

// Two thicknesses, three angles; values chosen so bilinear interpolation is checkable by hand.
bem::TabulatedSection small_table(bem::BeyondTable beyond) {
  std::vector<bem::TabulatedSection::Row> rows = {
      {0.10, -5, -0.2, 0.010, -0.05}, {0.10, 0, 0.3, 0.008, -0.06}, {0.10, 5, 0.8, 0.012, -0.07},
      {0.20, -5, -0.4, 0.020, -0.03}, {0.20, 0, 0.1, 0.016, -0.04}, {0.20, 5, 0.6, 0.024, -0.05}};
  bem::TableSettings t;
  t.beyond = beyond;
  return bem::TabulatedSection(rows, t);
}

}  // namespace

TEST(TabulatedSection, BilinearInterpolationInAlphaAndThickness) {
  const auto s = small_table(bem::BeyondTable::clip);
  // alpha 2.5 deg, t/c 0.15: mean of (0.55, 0.35) -> 0.45; cd mean of (0.010, 0.020) -> 0.015
  const auto c = s.evaluate(2.5 * kDeg, 0.15, 1e6);
  EXPECT_NEAR(c.cl, 0.45, 1e-12);
  EXPECT_NEAR(c.cd, 0.015, 1e-12);
  EXPECT_NEAR(c.cm, -0.055, 1e-12);  // mean of -0.065 and -0.045
}

TEST(TabulatedSection, ThicknessOutsideTheTableIsHeldAtTheNearestBlock) {
  const auto s = small_table(bem::BeyondTable::clip);
  EXPECT_NEAR(s.evaluate(0.0, 0.05, 1e6).cl, 0.3, 1e-12);
  EXPECT_NEAR(s.evaluate(0.0, 0.40, 1e6).cl, 0.1, 1e-12);
}

TEST(TabulatedSection, ClipRuleHoldsTheEndValuesPastTheTable) {
  const auto s = small_table(bem::BeyondTable::clip);
  EXPECT_NEAR(s.evaluate(20.0 * kDeg, 0.10, 1e6).cl, 0.8, 1e-12);
  EXPECT_NEAR(s.evaluate(-20.0 * kDeg, 0.10, 1e6).cd, 0.010, 1e-12);
}

// Flat plate (Hoerner, cd90 = 2): cl = 2 sin a cos a, cd = 2 sin^2 a; fully blended 10 deg past the table.
TEST(TabulatedSection, FlatPlateRuleReachesFlatPlateCoefficientsPastTheBlend) {
  const auto s = small_table(bem::BeyondTable::flat_plate);
  const double a = 45.0 * kDeg;
  const auto c = s.evaluate(a, 0.10, 1e6);
  EXPECT_NEAR(c.cl, 1.0, 1e-12);
  EXPECT_NEAR(c.cd, 1.0, 1e-12);
  // Half way through the blend (10 deg past the 5 deg end): mean of table end and flat plate.
  const double b = 10.0 * kDeg;
  const auto h = s.evaluate(b, 0.10, 1e6);
  EXPECT_NEAR(h.cl, 0.5 * (0.8 + 2.0 * std::sin(b) * std::cos(b)), 1e-12);
}

TEST(TabulatedSection, AMissingRowIsAGapAndIsRejected) {
  std::vector<bem::TabulatedSection::Row> rows = {{0.10, -5, -0.2, 0.01, 0}, {0.10, 0, 0.3, 0.01, 0},
                                                  {0.10, 5, 0.8, 0.01, 0},   {0.20, -5, -0.4, 0.02, 0},
                                                  {0.20, 5, 0.6, 0.02, 0}};
  try {
    bem::TabulatedSection s(rows);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gap"), std::string::npos) << e.what();
  }
}

// The shipped Clark Y model: at t/c = 0.117 and alpha = 0 the file's row gives cl = 0.5400
// (0.1/deg x 5.4 deg, the README's alpha_L0 = -5.4 deg for 11.7 %).
TEST(TabulatedSection, ShippedClarkYModelAtElevenPointSevenPercent) {
  const auto s = bem_test::proxy_table();
  EXPECT_NEAR(s.evaluate(0.0, 0.117, 2e6).cl, 0.54, 1e-3);
  EXPECT_EQ(s.thickness_ratios().size(), 8u);
  EXPECT_EQ(s.angles_deg().size(), 31u);
}

// The drag-shape setting (reference/ASSUMPTIONS.md "Section drag shape"): cd + k (cl - cl0)^2 on
// top of a section model, the lift untouched.
TEST(DragPolarSection, AtZeroKReturnsTheShippedTableBitForBit) {
  const auto table = bem_test::proxy_airfoil();
  const bem::DragPolarSection polar(table, 0.0, 0.3);
  for (double a = -30.0; a <= 30.0; a += 2.5)
    for (double tc : {0.06, 0.117, 0.2}) {
      const auto want = table->evaluate(a * kDeg, tc, 1e6);
      const auto got = polar.evaluate(a * kDeg, tc, 1e6);
      EXPECT_EQ(got.cl, want.cl) << a;
      EXPECT_EQ(got.cd, want.cd) << a;
      EXPECT_EQ(got.cm, want.cm) << a;
    }
}

TEST(DragPolarSection, AddsTheParabolaAtAKnownLift) {
  // The example linear section at 5 deg: cl = 0.98696, cd = 0.008 + 0.01 (cl - 0.3)^2 = 0.012719;
  // with k = 0.03 about cl0 = 0.3: + 0.03 * 0.68696^2 = 0.014157, cd = 0.026877.
  const auto inner = std::make_shared<bem::LinearSection>(bem_test::issue_linear_section());
  const bem::DragPolarSection polar(inner, 0.03, 0.3);
  const auto c = polar.evaluate(5.0 * kDeg, 0.12, 1e6);
  const double cl = 5.654867 * 10.0 * kDeg;
  EXPECT_NEAR(c.cl, cl, 1e-12);
  EXPECT_NEAR(c.cd, 0.008 + 0.01 * (cl - 0.3) * (cl - 0.3) + 0.03 * (cl - 0.3) * (cl - 0.3), 1e-12);
  EXPECT_NEAR(c.cd, 0.026877, 1e-6);
}

TEST(DragPolarSection, RejectsANegativeOrNonFiniteCoefficient) {
  const auto inner = std::make_shared<bem::LinearSection>(bem_test::issue_linear_section());
  EXPECT_THROW(bem::DragPolarSection(inner, -0.01, 0.3), std::invalid_argument);
  EXPECT_THROW(bem::DragPolarSection(inner, std::nan(""), 0.3), std::invalid_argument);
  EXPECT_THROW(bem::DragPolarSection(inner, 0.01, INFINITY), std::invalid_argument);
}
