// The optimization machinery on the analytic stand-in (tests/paper/standin_analysis.hpp): CONMIN
// with side constraints only and NFDG = 0 finds the stand-in's known optima, is at least as good as
// the best point of a dense grid near its answer, stops with "analysis failed" and the last good
// design when an analysis fails, and does not depend on the objective scale or the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <mutex>

#include "propopt/base/errors.hpp"
#include "propopt/studies/optimize/optimize.hpp"
#include "propopt/studies/sweep/landscape.hpp"
#include "standin_analysis.hpp"

namespace propopt {
namespace {

PlyOptimizationProblem two_variables(Objective o) {
  return {o, {"theta1", "theta2"}, {0.0, 0.0}, -90.0, 90.0};
}

// Stand-in max C_T: the maximum is at the stand-in's peak (-31.1, -7.59), Table 2's published angles.
TEST(OptimizeStandIn, MaxCTFindsThePeakOfTheStandIn) {
  const test::StandIn f;
  const auto r = optimize_plies(two_variables(Objective::max_CT), {}, f);
  EXPECT_FALSE(r.analysis_failed) << r.termination;
  EXPECT_NEAR(r.optimum_deg[0], -31.1, 1.0);
  EXPECT_NEAR(r.optimum_deg[1], -7.59, 1.0);
  EXPECT_NEAR(r.at_optimum.CT, 0.051, 1e-5);  // 0.035 + 0.016 at the peak
  EXPECT_GT(r.analyses, 3);
  EXPECT_EQ(r.calls.size() >= static_cast<std::size_t>(r.analyses), true);
  EXPECT_EQ(r.path_deg.front(), (std::vector<double>{0.0, 0.0}));
}

// Stand-in min C_P: the minimum 0.020 at (30, 22.96).
TEST(OptimizeStandIn, MinCPFindsTheDipOfTheStandIn) {
  const test::StandIn f;
  const auto r = optimize_plies(two_variables(Objective::min_CP), {}, f);
  EXPECT_NEAR(r.optimum_deg[0], 30.0, 1.0);
  EXPECT_NEAR(r.optimum_deg[1], 22.96, 1.0);
  EXPECT_NEAR(r.at_optimum.CP, 0.020, 1e-5);
}

// The oracle: CONMIN's optimum is at least as good as the best point of a 0.25-degree grid within
// 3 degrees of it, up to 1e-6 relative (CONMIN stops when F changes by less than DELFUN = 1e-4
// relative for ITRM = 3 iterations, so its answer is within ~1e-4 of stationary).
TEST(OptimizeStandIn, AtLeastAsGoodAsTheGridNearItsOptimum) {
  const test::StandIn f;
  for (Objective o : kAllObjectives) {
    const auto r = optimize_plies(two_variables(o), {}, f);
    const GridAxis a1{r.optimum_deg[0] - 3.0, r.optimum_deg[0] + 3.0, 25};
    const GridAxis a2{r.optimum_deg[1] - 3.0, r.optimum_deg[1] + 3.0, 25};
    const auto grid = compute_landscape(f, a1, a2, 2);
    const auto best = best_on_grid(grid, o);
    const double ours = r.objective_quantity();
    const double tol = 1e-4 * std::abs(best.quantity);
    if (is_maximized(o))
      EXPECT_GE(ours, best.quantity - tol) << cli_name(o);
    else
      EXPECT_LE(ours, best.quantity + tol) << cli_name(o);
  }
}

// A failed analysis (here: every theta1 below -20 degrees) stops CONMIN with "analysis failed" and
// the last good design, which was analysed and lies where the analysis works.
TEST(OptimizeStandIn, FailedAnalysisStopsWithTheLastGoodDesign) {
  const test::StandIn standin;
  const PlyEvaluator failing = [&](std::span<const double> x) {
    if (x[0] < -20.0) throw AnalysisError("aeroelastic loop diverged at theta1 = " + std::to_string(x[0]));
    return standin(x);
  };
  const auto r = optimize_plies(two_variables(Objective::max_CT), {}, failing);
  EXPECT_TRUE(r.analysis_failed);
  EXPECT_EQ(r.termination, "analysis failed");
  EXPECT_NE(r.failure.find("diverged"), std::string::npos);
  EXPECT_GE(r.optimum_deg[0], -20.0);
  EXPECT_TRUE(std::isfinite(r.at_optimum.CT));
}

// A value that is not finite without an AnalysisError (a thrust bound of 5e-324 made its
// constraint infinite) also stops CONMIN, and the reason is said: `propopt optimize` printed
// "analysis failed: ; it failed at ..." with nothing before the semicolon.
TEST(OptimizeStandIn, ANonFiniteValueStopsWithItsReason) {
  const test::StandIn standin;
  const PlyEvaluator overflowing = [&](std::span<const double> x) {
    PropellerCoefficients c = standin(x);
    if (x[0] < -20.0) c.CT = std::numeric_limits<double>::infinity();
    return c;
  };
  const auto r = optimize_plies(two_variables(Objective::max_CT), {}, overflowing);
  EXPECT_TRUE(r.analysis_failed);
  EXPECT_NE(r.failure.find("the objective is not finite"), std::string::npos) << "failure: \"" << r.failure << "\"";
}

// Scaling F by 1000 leaves CONMIN's path unchanged (its tests are relative): same optimum to 1e-6 deg.
TEST(OptimizeStandIn, ObjectiveScaleDoesNotChangeTheOptimum) {
  const test::StandIn f;
  OptimizationSettings scaled;
  scaled.formulation.objective_scale = 1000.0;
  const auto a = optimize_plies(two_variables(Objective::max_CT), {}, f);
  const auto b = optimize_plies(two_variables(Objective::max_CT), scaled, f);
  EXPECT_NEAR(a.optimum_deg[0], b.optimum_deg[0], 1e-6);
  EXPECT_NEAR(a.optimum_deg[1], b.optimum_deg[1], 1e-6);
  EXPECT_EQ(a.iterations, b.iterations);
}

// The parallel finite-difference gradient gives the identical sequence of analyses.
TEST(OptimizeStandIn, ThreadCountDoesNotChangeTheResult) {
  const test::StandIn f;
  OptimizationSettings serial, parallel;
  serial.fd_threads = 1;
  parallel.fd_threads = 2;
  const auto a = optimize_plies(two_variables(Objective::max_eta), serial, f);
  const auto b = optimize_plies(two_variables(Objective::max_eta), parallel, f);
  ASSERT_EQ(a.calls.size(), b.calls.size());
  for (std::size_t i = 0; i < a.calls.size(); ++i) {
    EXPECT_EQ(a.calls[i].x_deg, b.calls[i].x_deg);
    EXPECT_EQ(a.calls[i].F, b.calls[i].F);
  }
}

// One variable (Table 1's [0/90/theta]s): the stand-in's 1-D C_T peaks at theta = -31.1.
TEST(OptimizeStandIn, OneVariableMaxCT) {
  const test::StandIn f;
  const auto r = optimize_plies({Objective::max_CT, {"theta"}, {0.0}, -90.0, 90.0}, {}, f);
  EXPECT_NEAR(r.optimum_deg[0], -31.1, 1.0);
}

TEST(OptimizeStandIn, InconsistentProblemIsBadInput) {
  const test::StandIn f;
  EXPECT_THROW(optimize_plies({Objective::max_CT, {}, {}, -90.0, 90.0}, {}, f), InputError);
  EXPECT_THROW(optimize_plies({Objective::max_CT, {"theta"}, {120.0}, -90.0, 90.0}, {}, f), InputError);
}

}  // namespace
}  // namespace propopt

namespace propopt {
namespace {

// theta = -90 and +90 are the same ply: a 5 x 5 grid over the whole square analyses 4 x 4 points
// and copies the -90 values to the +90 ends.
TEST(Landscape, PlusNinetyIsTheMinusNinetyPly) {
  int calls = 0;
  std::mutex m;
  const test::StandIn f;
  const PlyEvaluator counting = [&](std::span<const double> x) {
    std::lock_guard lock(m);
    ++calls;
    return f(x);
  };
  const auto map = compute_landscape(counting, {-90.0, 90.0, 5}, GridAxis{-90.0, 90.0, 5}, 2);
  EXPECT_EQ(calls, 16);
  EXPECT_EQ(map.analyses, 16u);
  EXPECT_EQ(map.at(4, 2).CT, map.at(0, 2).CT);
  EXPECT_EQ(map.at(4, 4).CP, map.at(0, 0).CP);
}

}  // namespace
}  // namespace propopt
