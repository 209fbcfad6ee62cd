// The proxy propeller (Navy 5868-9) against the measured NACA TR 640 curves of
// reference/propeller-4102/experiment.csv, with the shipped geometry and Clark Y section model.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "bem_test_support.hpp"

namespace {

struct Measured {
  int blades;
  double beta75, J, CT, CP;
};

std::vector<Measured> tr640() {
  std::ifstream in(bem_test::proxy_dir() / "experiment.csv");
  std::vector<Measured> out;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> c;
    while (std::getline(ss, cell, ',')) c.push_back(cell);
    out.push_back({std::stoi(c[1]), std::stod(c[2]), std::stod(c[3]), std::stod(c[4]), std::stod(c[5])});
  }
  return out;
}

// Momentum model within 5 % of TR 640 at the measured points with attached flow on every element
// (root alpha below about 5 deg) and C_T >= 0.02 (near zero thrust a 5 % band is below the
// digitizing error): the paper's 2-blade 25 deg curve from J = 0.75, and the 3-blade 15 deg curve
// (no 2-blade 15 deg curve was digitized) for J in 0.25..0.75.
void expect_within_five_percent(int blades, double beta, double J_min, double J_max) {
  const auto p = bem_test::proxy_propeller(blades, beta);
  const auto s = bem_test::proxy_airfoil();
  int compared = 0;
  for (const auto& m : tr640()) {
    if (m.blades != blades || m.beta75 != beta || m.J < J_min || m.J > J_max || m.CT < 0.02) continue;
    const auto perf = bem::analyze(p, *s, {m.J, 1000.0}, bem::AnalysisSettings{});
    EXPECT_NEAR(perf.CT / m.CT, 1.0, 0.05) << blades << " blades, " << beta << " deg, J = " << m.J;
    EXPECT_NEAR(perf.CP / m.CP, 1.0, 0.05) << blades << " blades, " << beta << " deg, J = " << m.J;
    ++compared;
  }
  EXPECT_GE(compared, 6);
}

}  // namespace

TEST(ProxyTR640, TwoBladesTwentyFiveDegreesMomentumWithinFivePercent) {
  expect_within_five_percent(2, 25.0, 0.75, 2.0);
}

TEST(ProxyTR640, ThreeBladesFifteenDegreesMomentumWithinFivePercent) {
  expect_within_five_percent(3, 15.0, 0.25, 0.75);
}

// reference/propeller-4102/README.md ("What the paper's own numbers say", an independent scratch
// BEM): 2 blades, 15 deg, J = 0.5 gives C_T 0.052, C_P 0.033, eta 0.80 with momentum + Prandtl,
// and the simple (kinematic) theory gives C_T 0.073 there.
TEST(ProxyTR640, TwoBladesFifteenDegreesAtJHalfAgreesWithTheReferenceCheck) {
  const auto p = bem_test::proxy_propeller(2, 15.0);
  const auto s = bem_test::proxy_airfoil();
  const auto mom = bem::analyze(p, *s, {0.5, 1000.0}, bem::AnalysisSettings{});
  bem::AnalysisSettings kin;
  kin.inflow = bem::Inflow::kinematic;
  const auto k = bem::analyze(p, *s, {0.5, 1000.0}, kin);
  EXPECT_NEAR(mom.CT, 0.052, 0.052 * 0.03);
  EXPECT_NEAR(mom.CP, 0.033, 0.033 * 0.03);
  EXPECT_NEAR(mom.eta, 0.80, 0.02);
  EXPECT_NEAR(k.CT, 0.073, 0.073 * 0.03);
}

// The same check at the paper's Table 3 point: 2 blades, 25 deg, J = 0.8: 0.077, 0.073, 0.84.
TEST(ProxyTR640, TwoBladesTwentyFiveDegreesAtJPointEightAgreesWithTheReferenceCheck) {
  const auto p = bem_test::proxy_propeller(2, 25.0);
  const auto s = bem_test::proxy_airfoil();
  const auto mom = bem::analyze(p, *s, {0.8, 1000.0}, bem::AnalysisSettings{});
  EXPECT_NEAR(mom.CT, 0.077, 0.077 * 0.03);
  EXPECT_NEAR(mom.CP, 0.073, 0.073 * 0.03);
  EXPECT_NEAR(mom.eta, 0.84, 0.02);
}
