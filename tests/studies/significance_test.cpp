// The flat-objective rule: an optimum is "no significant optimum" when the objective is flat (at
// least a quarter of the landscape within CONMIN's own stopping threshold max(DABFUN, DELFUN |F|)
// of the best, or the whole variation below it) or when the optimum is no better than the metal
// blade (its improvement below the threshold). Two labels, for two different findings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "propopt/studies/paper/significance.hpp"

namespace propopt {
namespace {

// A built flat case: eta(theta1, theta2) = 0.75 + 1e-5 sin(theta1) cos(theta2) over the square, so it
// varies by 2e-5, far below 0.001 x 0.75.
TEST(FlatObjective, ABuiltFlatLandscapeHasNoSignificantOptimum) {
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i <= 36; ++i)
    for (int j = 0; j <= 36; ++j) {
      const double t1 = (-90.0 + 5.0 * i) * M_PI / 180.0, t2 = (-90.0 + 5.0 * j) * M_PI / 180.0;
      const double eta = 0.75 + 1e-5 * std::sin(t1) * std::cos(t2);
      lo = std::min(lo, eta);
      hi = std::max(hi, eta);
    }
  SignificanceInput in{true, hi, 0.74, lo, hi, -0.75, 0.0, 0.0};
  const Significance s = assess_significance(in);
  EXPECT_FALSE(s.significant);
  EXPECT_NEAR(s.threshold, 0.001 * 0.75, 1e-15);  // DABFUN = 0.001 |F0|, larger than DELFUN |F|
  EXPECT_NE(s.reason.find("variation"), std::string::npos) << s.reason;
  EXPECT_EQ(s.label(), "flat");  // its optimum beats the initial 0.74 by 0.01: better than the metal blade
}

// The same flat landscape on its grid: all 37 x 37 points are within the threshold of the best,
// so the row is "flat" although its optimum beats the metal blade (0.70) by 0.05.
TEST(FlatObjective, ABuiltFlatCaseIsFlat) {
  const SignificanceInput in{true, 0.75001, 0.70, 0.74999, 0.75001, -0.75, 0.0, 0.0};
  GridSample grid;
  for (int i = 0; i <= 36; ++i)
    for (int j = 0; j <= 36; ++j)
      grid.values.push_back(0.75 + 1e-5 * std::sin((-90.0 + 5.0 * i) * M_PI / 180.0) *
                                        std::cos((-90.0 + 5.0 * j) * M_PI / 180.0));
  const Significance s = assess_significance(in, grid);
  EXPECT_FALSE(s.significant);
  EXPECT_TRUE(s.flat);
  EXPECT_FALSE(s.no_better_than_metal);
  EXPECT_EQ(s.label(), "flat");
  EXPECT_EQ(s.within_threshold, 37u * 37u);
  EXPECT_NE(s.reason.find("1369 of 1369 grid points (100 %)"), std::string::npos) << s.reason;
}

// A built worse-than-metal case with a sharp optimum (like proxy Table 1 min C_P: 6 of 61
// points within the threshold): C_P = 0.0240 + 0.002 (theta/90)^2 on a 61-point line, the metal
// blade at 0.0238 (better than every laminate): "no better than the metal blade", not "flat".
TEST(FlatObjective, ABuiltWorseThanMetalCaseIsNoBetterThanMetal) {
  const SignificanceInput in{false, 0.0240, 0.0238, 0.0240, 0.0260, 0.0240, 0.0, 0.0};
  GridSample grid;
  for (int i = 0; i <= 60; ++i) {
    const double t = (-90.0 + 3.0 * i) / 90.0;
    grid.values.push_back(0.0240 + 0.002 * t * t);
  }
  grid.failed = 2;
  const Significance s = assess_significance(in, grid);
  EXPECT_FALSE(s.significant);
  EXPECT_FALSE(s.flat);
  EXPECT_TRUE(s.no_better_than_metal);
  EXPECT_EQ(s.label(), "no better than the metal blade");
  EXPECT_LT(s.fraction_within(), 0.25);
  EXPECT_EQ(s.grid_failed, 2u);
  const auto j = significance_json(s, s.significant);
  EXPECT_EQ(j.at("label"), "no better than the metal blade");
  EXPECT_EQ(j.at("grid").at("failed_points"), 2);
}

// A case where eta spans 0.7478-0.7534 over the square (well above the threshold), but the
// best point is only 0.003 % above the metal blade: no significant optimum.
TEST(FlatObjective, AnImprovementBelowTheThresholdIsNotSignificant) {
  SignificanceInput in{true, 0.7534, 0.7534 / 1.00003, 0.7478, 0.7534, -0.7500, 0.0, 0.0};
  const Significance s = assess_significance(in);
  EXPECT_FALSE(s.significant);
  EXPECT_NE(s.reason.find("improvement"), std::string::npos) << s.reason;
}

// A real optimum: C_T 22.9 % above the metal blade, varying 30 % over the square.
TEST(FlatObjective, AClearOptimumIsSignificant) {
  SignificanceInput in{true, 0.0440, 0.0358, 0.0340, 0.0440, -0.0360, 0.0, 0.0};
  EXPECT_TRUE(assess_significance(in).significant);
  // Minimizing C_P: an "optimum" above the metal blade's C_P improves by a negative amount.
  SignificanceInput worse{false, 0.0240, 0.0238, 0.0230, 0.0260, 0.0240, 0.0, 0.0};
  EXPECT_FALSE(assess_significance(worse).significant);
}

// The run's own DELFUN and DABFUN are used when they are set.
TEST(FlatObjective, UsesTheRunsOwnThresholds) {
  EXPECT_DOUBLE_EQ(conmin_stopping_threshold(0.0, 0.0, -0.05, 0.05), 5e-5);
  EXPECT_DOUBLE_EQ(conmin_stopping_threshold(0.0, 1e-6, -0.05, 0.05), 5e-6);   // DELFUN 1e-4 x 0.05
  EXPECT_DOUBLE_EQ(conmin_stopping_threshold(1e-3, 1e-6, -0.05, 0.05), 5e-5);  // DELFUN 1e-3
}

}  // namespace
}  // namespace propopt
