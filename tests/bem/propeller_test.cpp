// Propeller geometry: interpolation, the rigid rotation to beta_0.75, validation, blade elements.
#include <gtest/gtest.h>

#include "bem_test_support.hpp"

namespace {

bem::Propeller two_station_blade() {
  bem::Propeller p;
  p.diameter = 2.0;
  p.blades = 2;
  p.hub_radius_over_R = 0.2;
  p.stations = {{0.2, 0.10, 40.0, 0.20}, {1.0, 0.02, 10.0, 0.06}};
  return p;
}

}  // namespace

TEST(Propeller, LinearInterpolationBetweenStations) {
  const auto p = two_station_blade();
  EXPECT_NEAR(p.chord_over_D(0.6), 0.06, 1e-12);
  EXPECT_NEAR(p.beta_deg(0.6), 25.0, 1e-12);
  EXPECT_NEAR(p.t_over_c(0.6), 0.13, 1e-12);
}

TEST(Propeller, Beta75RotatesTheBladeAsARigidBody) {
  auto p = two_station_blade();
  p.beta75_deg = 30.0;  // beta(0.75) = 40 - 30 * 0.55/0.8 = 19.375 as drawn
  EXPECT_NEAR(p.beta_rotation_deg(), 30.0 - 19.375, 1e-12);
  EXPECT_NEAR(p.beta_deg(0.75), 30.0, 1e-12);
  EXPECT_NEAR(p.beta_deg(0.2) - p.beta_deg(1.0), 30.0, 1e-12);  // twist unchanged
}

// reference/propeller-4102/geometry.csv: beta_25_deg = beta_15_deg + 10 (TR 640 blades are turned
// in the hub); rotating the 15 degree column to beta75 = 25 must reproduce that column (to the
// 0.02 deg by which the tabulated beta(0.75) = 14.98 misses 15).
TEST(Propeller, ProxyRotatedToTwentyFiveDegreesMatchesTheTabulatedColumn) {
  const auto p15 = bem_test::proxy_propeller(2, 15.0);
  const auto p25 = bem_test::proxy_propeller(2, 25.0);
  EXPECT_NEAR(p25.beta_deg(0.75), 25.0, 1e-12);
  EXPECT_NEAR(p25.beta_deg(0.2), 46.50, 0.03);
  EXPECT_NEAR(p25.beta_deg(1.0), 21.50, 0.03);
  EXPECT_NEAR(p25.beta_deg(0.5) - p15.beta_deg(0.5), 10.0, 1e-12);
}

TEST(Propeller, ValidationNamesTheStationAndField) {
  auto p = two_station_blade();
  p.stations[1].chord_over_D = -0.01;
  try {
    p.validate();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stations[1].chord_over_D must be > 0"), std::string::npos) << e.what();
  }
  p = two_station_blade();
  p.stations[1].r_over_R = 0.1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

// Equal-width annuli hub..tip, properties at the midpoints (the paper's 19 blade elements).
TEST(BladeElements, NineteenEqualAnnuliFromHubToTip) {
  const auto p = two_station_blade();
  const auto e = bem::blade_elements(p, 19);
  ASSERT_EQ(e.size(), 19u);
  const double dr = (1.0 - 0.2) / 19.0;
  EXPECT_NEAR(e.front().r_inner, 0.2, 1e-15);
  EXPECT_NEAR(e.back().r_outer, 1.0, 1e-15);
  EXPECT_NEAR(e[9].r, 0.2 + 9.5 * dr, 1e-15);
  EXPECT_NEAR(e[9].dr, dr, 1e-15);
  EXPECT_NEAR(e[9].chord, 2.0 * p.chord_over_D(e[9].r), 1e-15);
}

TEST(BladeElements, ChordScaleMultipliesEveryChord) {
  auto p = two_station_blade();
  p.chord_scale = 0.6;
  EXPECT_NEAR(p.chord_over_D(0.6), 0.036, 1e-12);
}
