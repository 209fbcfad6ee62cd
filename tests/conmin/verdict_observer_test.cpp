// The verdict's mathematics (Lawson-Hanson NNLS, the first-order check) on problems whose
// multipliers are known by hand, and the observer hook: observing a run changes no call, bit for
// bit, and its snapshots describe the iteration (direction kinds, push-off factors, steps).
#include <gtest/gtest.h>

#include <cmath>
#include <conmin/conmin.hpp>
#include <conmin/verdict.hpp>
#include <cstring>
#include <string>

#include "legacy_case.hpp"
#include "reference_problems.hpp"

namespace {

using conmin_test::load_legacy_case;
using conmin_test::reference_problem;

// Lawson & Hanson (1974), ch. 23: min ||A z - b|| with z >= 0. A = I, b = (1, -2): z = (1, 0).
TEST(NonnegativeLeastSquares, IdentityClipsTheNegativeEntry) {
  const std::vector<double> a{1, 0, 0, 1};  // column-major 2x2
  const auto z = conmin::nonnegative_least_squares(a, 2, std::vector<double>{1, -2});
  ASSERT_EQ(z.size(), 2u);
  EXPECT_NEAR(z[0], 1.0, 1e-14);
  EXPECT_EQ(z[1], 0.0);
}

// Three columns in the plane, b inside the cone of columns 1 and 2: the unconstrained least
// squares is not unique; NNLS must reproduce b exactly with non-negative weights.
TEST(NonnegativeLeastSquares, ReproducesAPointInsideTheCone) {
  const std::vector<double> a{1, 0, 1, 1, -1, 0};
  const std::vector<double> b{2, 1};
  const auto z = conmin::nonnegative_least_squares(a, 2, b);
  for (double v : z) EXPECT_GE(v, 0.0);
  EXPECT_NEAR(a[0] * z[0] + a[2] * z[1] + a[4] * z[2], 2.0, 1e-12);
  EXPECT_NEAR(a[1] * z[0] + a[3] * z[1] + a[5] * z[2], 1.0, 1e-12);
}

// min x1 + x2 s.t. 1 - x1 <= 0, 1 - x2 <= 0: at (1, 1), lambda = (1, 1) exactly, a KKT point.
TEST(FirstOrderVerdict, LinearProgramCornerIsKkt) {
  conmin::PointDerivatives p;
  p.x = {1, 1};
  p.f = 2;
  p.g = {0, 0};
  p.df = {1, 1};
  p.dg = {{-1, 0}, {0, -1}};
  const auto v = conmin::first_order_verdict(p);
  EXPECT_EQ(v.kind, conmin::VerdictKind::kkt_point) << v.text;
  EXPECT_EQ(v.text, "KKT point within tolerance");
  ASSERT_EQ(v.kkt.multipliers.size(), 2u);
  EXPECT_NEAR(v.kkt.multipliers[0].value, 1.0, 1e-12);
  EXPECT_NEAR(v.kkt.multipliers[1].value, 1.0, 1e-12);
  EXPECT_LT(v.kkt.stationarity, 1e-12);
}

// The same corner with the objective x1 - x2: the gradient points out of the cone (lambda_2
// would have to be negative), so (1, 1) is not an optimum.
TEST(FirstOrderVerdict, WrongSignMultiplierIsNotAnOptimum) {
  conmin::PointDerivatives p;
  p.x = {1, 1};
  p.g = {0, 0};
  p.df = {1, -1};
  p.dg = {{-1, 0}, {0, -1}};
  const auto v = conmin::first_order_verdict(p);
  EXPECT_EQ(v.kind, conmin::VerdictKind::not_optimal);
  EXPECT_EQ(v.text.rfind("stopped, not an optimum:", 0), 0u) << v.text;
  EXPECT_NEAR(v.kkt.stationarity, 1.0, 1e-12);
}

// A constraint violated beyond CONMIN's CTMIN (0.004 by default) is reported before anything
// else, by its amount and against that tolerance.
TEST(FirstOrderVerdict, ViolationNamesTheConstraintAndAmount) {
  conmin::PointDerivatives p;
  p.x = {0};
  p.g = {-1, 6.2e-3};
  p.df = {0};
  p.dg = {{1}, {1}};
  const auto v = conmin::first_order_verdict(p);
  EXPECT_EQ(v.kind, conmin::VerdictKind::infeasible);
  EXPECT_EQ(v.text.rfind("infeasible by 0.0062 (g2", 0), 0u) << v.text;
  EXPECT_NE(v.text.find("CONMIN's CTMIN, is 0.004"), std::string::npos) << v.text;
}

// 0 < g <= CTMIN is what CONMIN itself calls satisfied: feasible within CTMIN, the strict
// violation said beside it with the hint to lower CTMIN, and named by the file's name.
TEST(FirstOrderVerdict, ConstraintInsideCtminIsFeasibleWithinIt) {
  conmin::PointDerivatives p;
  p.x = {1};
  p.f = 1;
  p.g = {1.44e-3};
  p.df = {-1};
  p.dg = {{1}};
  const auto v = conmin::first_order_verdict(p, {}, {}, {"stress in bar 2"});
  EXPECT_EQ(v.kind, conmin::VerdictKind::kkt_point) << v.text;
  EXPECT_EQ(v.text, "KKT point within tolerance; feasible within CONMIN's CTMIN = 0.004: g1 (stress in bar 2) = "
                    "+0.00144 (strictly violated; lower CTMIN for a design with g <= 0)");
  ASSERT_EQ(v.kkt.tolerated.size(), 1u);
}

// A linear constraint gets CONMIN's CTLMIN (0.001 by default): g = 0.00144 is beyond it.
TEST(FirstOrderVerdict, LinearConstraintUsesCtlmin) {
  conmin::PointDerivatives p;
  p.x = {1};
  p.g = {1.44e-3};
  p.df = {-1};
  p.dg = {{1}};
  p.linear = {true};
  const auto v = conmin::first_order_verdict(p);
  EXPECT_EQ(v.kind, conmin::VerdictKind::infeasible) << v.text;
  EXPECT_NE(v.text.find("CONMIN's CTLMIN, is 0.001"), std::string::npos) << v.text;
}

// With no positive multiplier the verdict names the nearest constraint and its g (lesson 08).
TEST(FirstOrderVerdict, NoMultiplierNamesTheNearestConstraint) {
  conmin::PointDerivatives p;
  p.x = {0.5, 0.5};
  p.g = {-0.094, -0.5};
  p.df = {1, 0};  // -grad f = (-1, 0) lies outside the cone of grad g1 = (1, 1): multiplier 0
  p.dg = {{1, 1}, {0, 1}};
  const auto v = conmin::first_order_verdict(p);
  EXPECT_EQ(v.kind, conmin::VerdictKind::not_optimal) << v.text;
  EXPECT_NE(v.text.find("the nearest constraint, g1, has g = -0.094 and multiplier 0"), std::string::npos) << v.text;
}

// A lower bound with a positive multiplier: min x on 2 <= x: mu = 1.
TEST(FirstOrderVerdict, BoundMultiplier) {
  conmin::PointDerivatives p;
  p.x = {2};
  p.f = 2;
  p.df = {1};
  p.lower = {2};
  p.upper = {10};
  const auto v = conmin::first_order_verdict(p);
  EXPECT_EQ(v.kind, conmin::VerdictKind::kkt_point) << v.text;
  ASSERT_EQ(v.kkt.multipliers.size(), 1u);
  EXPECT_EQ(v.kkt.multipliers[0].kind, conmin::Multiplier::Kind::lower_bound);
  EXPECT_NEAR(v.kkt.multipliers[0].value, 1.0, 1e-12);
}

// A bound 5 % of its size away is not active: min -x on 0 <= x <= 100 at x = 95 is not an
// optimum (the bound's multiplier would have to absorb df = -1 at a slack of 5).
TEST(FirstOrderVerdict, DistantBoundIsNotActive) {
  conmin::PointDerivatives p;
  p.x = {95};
  p.f = -95;
  p.df = {-1};
  p.lower = {0};
  p.upper = {100};
  const auto v = conmin::first_order_verdict(p);
  EXPECT_EQ(v.kind, conmin::VerdictKind::not_optimal) << v.text;
  EXPECT_TRUE(v.kkt.multipliers.empty());
}

// Central differences of x1^3 + x1*x2 at (2, 3): (3*4 + 3, 2) to ~1e-9.
TEST(CentralDifferences, CubicToNineDigits) {
  std::vector<double> df;
  std::vector<std::vector<double>> dg;
  conmin::central_difference_gradients(
      [](std::span<const double> x, double& f, std::span<double> g) {
        f = x[0] * x[0] * x[0] + x[0] * x[1];
        g[0] = x[1] - x[0];
      },
      std::vector<double>{2, 3}, 1, df, dg);
  EXPECT_NEAR(df[0], 15.0, 1e-8);
  EXPECT_NEAR(df[1], 2.0, 1e-8);
  EXPECT_NEAR(dg[0][0], -1.0, 1e-9);
  EXPECT_NEAR(dg[0][1], 1.0, 1e-9);
}

bool bitwise_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Observing never changes a call: every legacy case, observed and not, bit for bit.
TEST(Observer, ObservedRunsAreBitIdentical) {
  const std::pair<const char*, const char*> cases[] = {
      {"manual_ex1_rosen_suzuki_fd", "rosen_suzuki"}, {"manual_ex2_rosen_suzuki_analytic", "rosen_suzuki"},
      {"manual_ex3_three_bar_truss", "three_bar_truss"}, {"tp37", "tp37"}, {"hs35_fd", "hs35"},
      {"unc_rosenbrock2d_fd", "rosenbrock2d"}, {"unc_extrosen10_analytic", "extrosen10"}};
  for (const auto& [name, problem] : cases) {
    const auto lc = load_legacy_case(name, false);
    auto rp = conmin_test::reference_problem_of(lc, problem);
    conmin::MinimizeSettings plain;
    plain.options = lc.options;
    plain.record_calls = true;
    auto observed = plain;
    std::size_t events = 0;
    observed.observer = [&events](const conmin::IterationState&) { ++events; };
    const auto a = conmin::minimize(rp.problem, rp.x0, plain);
    const auto b = conmin::minimize(rp.problem, rp.x0, observed);
    ASSERT_EQ(a.calls.size(), b.calls.size()) << name;
    for (std::size_t k = 0; k < a.calls.size(); ++k) {
      ASSERT_EQ(a.calls[k].x.size(), b.calls[k].x.size());
      for (std::size_t i = 0; i < a.calls[k].x.size(); ++i) ASSERT_TRUE(bitwise_equal(a.calls[k].x[i], b.calls[k].x[i]));
      ASSERT_TRUE(bitwise_equal(a.calls[k].obj, b.calls[k].obj));
    }
    EXPECT_GE(events, 2u * static_cast<std::size_t>(a.iterations)) << name;
  }
}

// Rosen-Suzuki (manual example 1): the first iteration has no active constraint (steepest
// descent from x0 = 1), later ones with active constraints are feasible directions whose
// push-off factors follow theta = THETA (1 - g/CT)^2 from the active g; the direction event's
// step times the direction is the accepted change of x.
TEST(Observer, RosenSuzukiSnapshotsDescribeTheMethod) {
  const auto lc = load_legacy_case("manual_ex1_rosen_suzuki_fd", false);
  const auto rp = reference_problem("rosen_suzuki");
  conmin::MinimizeSettings s;
  s.options = lc.options;
  std::vector<conmin::IterationState> events;
  s.observer = [&events](const conmin::IterationState& e) { events.push_back(e); };
  const auto sum = conmin::minimize(rp.problem, rp.x0, s);
  ASSERT_FALSE(events.empty());
  int feasible = 0;
  const conmin::IterationState* gradients = nullptr;
  for (const auto& e : events) {
    if (e.event == conmin::SolverEvent::gradients) gradients = &e;
    if (e.event != conmin::SolverEvent::direction) continue;
    if (e.iter == 1) {
      EXPECT_EQ(e.direction_kind, conmin::DirectionKind::steepest_descent);
    }
    if (e.direction_kind != conmin::DirectionKind::feasible) continue;
    ++feasible;
    ASSERT_NE(gradients, nullptr);
    ASSERT_EQ(e.push_off.size(), e.active.size());
    for (std::size_t k = 0; k < e.active.size(); ++k) {
      const double g = gradients->g[static_cast<std::size_t>(e.active[k] - 1)];
      const double theta = std::min(50.0, (1.0 - g / e.ct) * (1.0 - g / e.ct));  // THETA = 1
      EXPECT_NEAR(e.push_off[k], theta, 1e-12 * std::max(1.0, theta));
    }
  }
  EXPECT_GT(feasible, 0);
  EXPECT_EQ(static_cast<int>(sum.history.size()), sum.iterations + 1);
}

}  // namespace
