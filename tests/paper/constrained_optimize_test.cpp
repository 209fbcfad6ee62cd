// Constrained ply-angle optimization: CONMIN's method of feasible directions on the
// analytic stand-in (tests/paper/standin_analysis.hpp) with a thrust constraint, minimum C_P
// subject to C_T >= a value, checked against a dense grid restricted to the feasible set, for a
// one- and a two-variable laminate; the active constraint appears in the iteration history with
// feasible directions; and the same problem on the real coupled analysis (1 variable, default case).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fem/modal.hpp"
#include "propopt/coupling/ply_stress.hpp"
#include "propopt/studies/optimize/constrained_study.hpp"
#include "propopt/studies/optimize/design_evaluation.hpp"
#include "propopt/studies/optimize/optimize.hpp"
#include "propopt/studies/optimize/optimize_case.hpp"
#include "propopt/studies/sweep/landscape.hpp"
#include "standin_analysis.hpp"

namespace propopt {
namespace {

// C_T >= min_CT as the constraint list of a case would give it.
std::vector<DesignConstraint> thrust_at_least(double min_CT) {
  DesignConstraint c;
  c.kind = ConstraintKind::thrust;
  c.source = "test";
  c.min_CT = min_CT;
  return {c};
}

DesignEvaluator standin_design(const test::StandIn& f, const std::vector<DesignConstraint>& cs) {
  return [&f, &cs](std::span<const double> deg) {
    DesignPoint d;
    d.coefficients = f(deg);
    d.responses.CT = d.coefficients.CT;
    for (const auto& c : cs) d.g.push_back(normalized_g(c, d.responses));
    return d;
  };
}

// CONMIN ends inside its constraint band: it accepts 0 < g <= CTMIN as feasible, and near a
// constraint its push-off keeps the iterate off g = 0 (measured, 1 variable: g = -0.0005,
// 0.1 deg short of the boundary). So the oracle is the best C_P over the grid points feasible by
// CONMIN's margin, g = 1 - C_T/min_CT <= -CTMIN (CTMIN = 0.004, the legacy default).
constexpr double kCtmin = 0.004;

double best_feasible_CP(const test::StandIn& f, const std::vector<std::vector<double>>& points, double min_CT) {
  double best = INFINITY;
  for (const auto& p : points) {
    const auto c = f(p);
    if (1.0 - c.CT / min_CT <= -kCtmin) best = std::min(best, c.CP);
  }
  return best;
}

// CONMIN's defaults stop on the stand-in's shallow C_P (0.020..0.023) after a change below
// DABFUN = 0.001 |F0| = 2e-5 for ITRM = 3 iterations, far from the constrained minimum (measured:
// at (2.15, 8.56) deg with g = -0.051, C_P 2.3 % above the feasible grid's best). These tests check
// where the constrained solution is, so they let CONMIN run to convergence: DABFUN 1e-10,
// DELFUN 1e-7, ITMAX 200.
OptimizationSettings converged_settings() {
  OptimizationSettings s;
  conmin::set_by_name(s.conmin, "DABFUN", 1e-10);
  conmin::set_by_name(s.conmin, "DELFUN", 1e-7);
  conmin::set_by_name(s.conmin, "ITMAX", 200);
  return s;
}

bool feasible_direction_with_active_thrust(const PlyOptimizationResult& r) {
  return std::any_of(r.iterations_log.begin(), r.iterations_log.end(), [](const ConstrainedIteration& it) {
    return it.direction == "feasible" && std::find(it.active.begin(), it.active.end(), 1) != it.active.end();
  });
}

// One variable: the stand-in with its C_T peak at theta = -31.1 deg and its C_P dip at +30 deg,
// where C_T = 0.035 + 0.016 exp(-61.1^2 / 2450) = 0.0385: C_T >= 0.040 holds for
// |theta + 31.1| <= 35 sqrt(2 ln 3.2) = 53.38, so the constrained minimum is at theta = 22.28 deg,
// on the constraint. Grid: 0.01 deg over -90..90, restricted to C_T >= 0.040 by CONMIN's margin.
TEST(ConstrainedOptimizeStandIn, OneVariableMinCPAtEqualThrustMatchesTheFeasibleGrid) {
  const test::StandIn f{0.5, -31.1, 0.0, 30.0, 0.0};
  const auto cs = thrust_at_least(0.040);
  const PlyOptimizationProblem p{Objective::min_CP, {"theta"}, {0.0}, -90.0, 90.0};
  const auto r = optimize_plies(p, converged_settings(), cs, standin_design(f, cs));
  ASSERT_FALSE(r.analysis_failed) << r.termination;
  std::vector<std::vector<double>> grid;
  for (int i = 0; i <= 18000; ++i) grid.push_back({-90.0 + 0.01 * i});
  const double best = best_feasible_CP(f, grid, 0.040);
  // Feasible within CONMIN's CTMIN of g, and no worse than the feasible grid by more than
  // CONMIN's stopping tolerance (1e-4 relative).
  ASSERT_EQ(r.design_at_optimum.g.size(), 1u);
  EXPECT_LE(r.design_at_optimum.g[0], kCtmin);
  EXPECT_LE(r.at_optimum.CP, best + 1e-4 * best) << "theta " << r.optimum_deg[0] << " g " << r.design_at_optimum.g[0]
                                                  << " " << r.termination << " iter " << r.iterations;
  // The unconstrained dip is infeasible, so the answer lies on the constraint: g ~ 0, active.
  EXPECT_NEAR(r.design_at_optimum.g[0], 0.0, kCtmin);
  EXPECT_EQ(r.active, (std::vector<int>{0}));
  EXPECT_NEAR(r.optimum_deg[0], 22.28, 0.1);
  EXPECT_TRUE(feasible_direction_with_active_thrust(r));
}

// Two variables: the stand-in of Table 2 (C_T peak at (-31.1, -7.59), C_P dip at (30, 22.96),
// C_T = 0.0374 there); C_T >= 0.042. Grid: 0.25 deg over the square, restricted to the feasible set
// by CONMIN's margin.
TEST(ConstrainedOptimizeStandIn, TwoVariablesMinCPAtEqualThrustMatchesTheFeasibleGrid) {
  const test::StandIn f;
  const auto cs = thrust_at_least(0.042);
  const PlyOptimizationProblem p{Objective::min_CP, {"theta1", "theta2"}, {0.0, 0.0}, -90.0, 90.0};
  const auto r = optimize_plies(p, converged_settings(), cs, standin_design(f, cs));
  ASSERT_FALSE(r.analysis_failed) << r.termination;
  std::vector<std::vector<double>> grid;
  for (int i = 0; i <= 720; ++i)
    for (int j = 0; j <= 720; ++j) grid.push_back({-90.0 + 0.25 * i, -90.0 + 0.25 * j});
  const double best = best_feasible_CP(f, grid, 0.042);
  EXPECT_LE(r.design_at_optimum.g[0], kCtmin);
  EXPECT_LE(r.at_optimum.CP, best + 1e-4 * best) << "theta " << r.optimum_deg[0] << ", " << r.optimum_deg[1] << " g "
                                                  << r.design_at_optimum.g[0] << " " << r.termination << " iter " << r.iterations;
  EXPECT_EQ(r.active, (std::vector<int>{0}));
  EXPECT_TRUE(feasible_direction_with_active_thrust(r));
  // The history's g are CONMIN's: one per iteration, the same as the calls recorded.
  ASSERT_FALSE(r.iterations_log.empty());
  for (const auto& it : r.iterations_log) EXPECT_EQ(it.g.size(), 1u);
}

// A constraint that is never near its bound leaves the run unconstrained (no active set, the
// directions steepest descent / conjugate) and at the unconstrained optimum.
TEST(ConstrainedOptimizeStandIn, AnInactiveConstraintChangesNothing) {
  const test::StandIn f;
  const auto cs = thrust_at_least(0.010);
  const PlyOptimizationProblem p{Objective::min_CP, {"theta1", "theta2"}, {0.0, 0.0}, -90.0, 90.0};
  const auto constrained = optimize_plies(p, {}, cs, standin_design(f, cs));
  const auto plain = optimize_plies(p, {}, f);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(constrained.optimum_deg[i], plain.optimum_deg[i], 1e-3);
  EXPECT_NEAR(constrained.at_optimum.CP, plain.at_optimum.CP, 1e-9);
  EXPECT_TRUE(constrained.active.empty());
  for (const auto& it : constrained.iterations_log) EXPECT_NE(it.direction, "feasible");
}

}  // namespace
}  // namespace propopt

namespace propopt {
namespace {

// The default case (the proxy propeller) with T300/5208's strengths and a density written in, as
// the reproduction's constrained study does (reference/constrained-study.json).
Case case_with_strengths() {
  Case c = load_optimization_case(std::nullopt).analysis_case;
  c.material.strengths = fem::Strengths{1500e6, 1500e6, 40e6, 246e6, 68e6};
  c.material_density = 1550;
  c.material_density_given = true;
  return c;
}

// The real coupled analysis, one variable ([0/90/theta]s at Table 3's J = 0.8, beta75 = 25 deg):
// minimum C_P subject to C_T >= the metal blade's and Tsai-Wu <= 1/1.5, against a 1-degree grid
// over -90..90 restricted to the points where both hold. CONMIN's answer must be feasible within
// CTMIN = 0.004 and no worse than the best feasible grid point by more than 5e-4 relative (its
// stopping rules; the same allowance as the unconstrained oracle test).
TEST(ConstrainedOptimizeCoupled, OneVariableMinCPAtMetalThrustAgainstTheFeasibleGrid) {
  const Case c = case_with_strengths();
  const CoupledAnalysis analysis(c);
  const LaminateSpec laminate = c.stack("[0/90/theta]s");
  const OperatingCondition op{0.8, 25.0};
  DesignConstraint thrust, strength;
  thrust.kind = ConstraintKind::thrust;
  thrust.min_CT_is_metal = true;
  strength.kind = ConstraintKind::tsai_wu;
  strength.safety_factor = 1.5;
  std::vector<DesignConstraint> cs{thrust, strength};
  resolve_bounds(cs, analysis.run_metal(op).CT, c.propeller.blades, c.operating.rpm);
  const DesignEvaluator evaluate = design_evaluator(analysis, laminate, op, cs);
  const PlyOptimizationProblem p{Objective::min_CP, {"theta"}, {0.0}, -90.0, 90.0};
  const auto r = optimize_plies(p, {}, cs, evaluate);
  ASSERT_FALSE(r.analysis_failed) << r.failure;
  double best = INFINITY;
  int feasible = 0;
  for (int i = 0; i <= 180; ++i) {
    const std::vector<double> x{-90.0 + i};
    const DesignPoint d = evaluate(x);
    if (d.g[0] <= 0.0 && d.g[1] <= 0.0) {
      ++feasible;
      best = std::min(best, d.coefficients.CP);
    }
  }
  ASSERT_GT(feasible, 0);
  ASSERT_EQ(r.design_at_optimum.g.size(), 2u);
  EXPECT_LE(r.design_at_optimum.g[0], kCtmin);
  EXPECT_LE(r.design_at_optimum.g[1], 0.004);
  EXPECT_LE(r.at_optimum.CP, best * (1.0 + 5e-4));
  EXPECT_GT(r.design_at_optimum.responses.tsai_wu, 0.0);
}

}  // namespace
}  // namespace propopt

namespace propopt {
namespace {

// The centrifugal load of the ply stresses: its consistent spanwise nodal forces add up to the
// blade's centrifugal force at the root, F(0) = rho omega^2 int A(s) (r_hub + s) ds
// (BladeGeometry::centrifugal_force, exact Gauss quadrature on both sides).
TEST(ConstrainedOptimizeCoupled, CentrifugalNodalLoadsAddUpToTheRootForce) {
  const Case c = case_with_strengths();
  const BladeGeometry g(c.propeller, c.structure, c.analysis.elements);
  const double omega = 2.0 * 3.141592653589793 * 1000.0 / 60.0;
  const Eigen::VectorXd f = centrifugal_nodal_loads(g, 1550.0, omega);
  double spanwise = 0.0, other = 0.0;
  for (int n = 0; n < static_cast<int>(f.size()) / fem::kDofPerNode; ++n) {
    spanwise += f(fem::dof_index(n, fem::kU));
    other += std::abs(f(fem::dof_index(n, fem::kW))) + std::abs(f(fem::dof_index(n, fem::kV)));
  }
  const double root = g.centrifugal_force(0.0, 1550.0, omega);
  EXPECT_GT(root, 0.0);
  EXPECT_NEAR(spanwise / root, 1.0, 1e-10);
  EXPECT_EQ(other, 0.0);
}

// The responses of one design are those of the analysis they come from: the tip deflection of the
// coupled result, the first natural frequency of the same clamped plate (fem::natural_modes asked
// for 3 modes), and g of each constraint as design_constraints.hpp normalises it.
TEST(ConstrainedOptimizeCoupled, ResponsesAreThoseOfTheAnalysis) {
  const Case c = case_with_strengths();
  const CoupledAnalysis analysis(c);
  const std::vector<double> plies = c.stack("[0/90/theta]s").ply_angles(std::vector<double>{-22.5});
  const OperatingCondition op{0.5, 15.0};
  DesignConstraint deflection, frequency, strength;
  deflection.kind = ConstraintKind::tip_deflection;
  deflection.max_deflection_m = 0.05;
  frequency.kind = ConstraintKind::frequency;
  strength.kind = ConstraintKind::max_stress;
  strength.safety_factor = 2.0;
  std::vector<DesignConstraint> cs{deflection, frequency, strength};
  resolve_bounds(cs, 0.0, c.propeller.blades, c.operating.rpm);
  EXPECT_NEAR(cs[1].required_hz, 1.1 * 2 * 1000.0 / 60.0, 1e-12);
  const DesignPoint d = evaluate_design(analysis, plies, op, cs);
  const CoupledResult r = analysis.run(plies, op);
  EXPECT_EQ(d.responses.tip_deflection_m, r.tip_deflection_m);
  EXPECT_EQ(d.coefficients.CT, r.CT);
  const auto blade = analysis.structure(plies);
  const auto& p = blade->plate();
  fem::ModalSettings ms;
  ms.modes = 3;
  const auto modes = fem::natural_modes(p.mesh(), p.material(), p.layup(), fem::PlyDensities::uniform(1550.0), p.boundary(),
                                        p.settings(), ms);
  EXPECT_NEAR(d.responses.first_frequency_hz / modes[0].frequency_hz, 1.0, 1e-8);
  EXPECT_NEAR(d.g[0], std::abs(r.tip_deflection_m) / 0.05 - 1.0, 1e-15);
  EXPECT_NEAR(d.g[1], 1.0 - d.responses.first_frequency_hz / cs[1].required_hz, 1e-15);
  EXPECT_NEAR(d.g[2], 2.0 * d.responses.max_stress - 1.0, 1e-15);
  EXPECT_GT(d.responses.max_stress, 0.0);
}

}  // namespace
}  // namespace propopt

namespace propopt {
namespace {

// The reproduction's constrained study (reference/constrained-study.json) at Table 3's operating
// point on the default case, with a coarse 5 x 5 grid: the thrust bound is active at CONMIN's
// answer (the metal blade's C_T, g1 within CTMIN), the Tsai-Wu bound is not, the iterations used
// feasible directions, and the outputs carry the constraints, the active set and the grid oracle.
TEST(ConstrainedStudy, TableThreePointHasTheThrustBoundActive) {
  const OptimizationCase base = load_optimization_case(std::nullopt);
  const PaperTables paper = load_paper_tables(default_paper_tables_path());
  const auto study = run_constrained_study("proxy", base.analysis_case, paper, {"3"}, base.settings, 5, 2);
  ASSERT_TRUE(study.has_value());
  ASSERT_EQ(study->points.size(), 1u);
  const ConstrainedPoint& p = study->points[0];
  EXPECT_EQ(p.op.J, 0.8);
  EXPECT_EQ(p.op.beta75_deg, 25.0);
  ASSERT_FALSE(p.conmin.analysis_failed) << p.conmin.failure;
  EXPECT_EQ(p.conmin.active, (std::vector<int>{0}));
  EXPECT_LE(p.conmin.design_at_optimum.g[0], kCtmin);
  EXPECT_LT(p.conmin.design_at_optimum.g[1], -0.1);
  EXPECT_EQ(*p.conmin.constraints[0].min_CT, p.metal.CT);
  EXPECT_TRUE(std::any_of(p.conmin.iterations_log.begin(), p.conmin.iterations_log.end(),
                          [](const ConstrainedIteration& it) { return it.direction == "feasible"; }));
  ASSERT_TRUE(p.best_feasible.has_value());
  EXPECT_EQ(p.grid.size(), 25u);
  const auto j = constrained_json(*study);
  EXPECT_EQ(j.at("operating_points")[0].at("active_set").at("IC"), (std::vector<int>{1}));
  std::ostringstream md;
  section_constrained(md, *study);
  EXPECT_NE(md.str().find("## Constrained designs"), std::string::npos);
}

// None of the study's tables among those run: no study (report.md and the outputs stay as before).
TEST(ConstrainedStudy, NoTwoVariableTableNoStudy) {
  const OptimizationCase base = load_optimization_case(std::nullopt);
  const PaperTables paper = load_paper_tables(default_paper_tables_path());
  EXPECT_FALSE(run_constrained_study("proxy", base.analysis_case, paper, {"1"}, base.settings, 5, 1).has_value());
}

}  // namespace
}  // namespace propopt
