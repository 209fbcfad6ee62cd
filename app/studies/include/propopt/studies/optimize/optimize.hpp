// One ply-angle optimization of the paper (a row of Tables 1-3): CONMIN with only the side
// constraints -90 <= theta <= 90, its own forward-difference gradients (NFDG = 0), on the coupled
// analysis seen as a function of the free ply angles.
#pragma once

#include <string>
#include <vector>

#include <conmin/conmin.hpp>

#include "propopt/case_formats/optimize_settings.hpp"
#include "propopt/studies/optimize/design_evaluation.hpp"
#include "propopt/studies/optimize/optimize_objective.hpp"
#include "propopt/studies/sweep/landscape.hpp"

namespace propopt {

struct PlyOptimizationProblem {
  Objective objective = Objective::max_CT;
  std::vector<std::string> variables;  // theta / theta1, theta2 (names from the laminate)
  std::vector<double> start_deg;       // one per variable
  double lower_deg = -90.0, upper_deg = 90.0;
};

// One request CONMIN made (as trace.csv of `propopt conmin` records it): an analysis ("obj") or a
// gradient request ("grad", x the current point); with the coefficients of the analysis at x.
struct AnalysisCall {
  int call = 0;                 // 1-based, in CONMIN's order
  bool gradient = false;
  bool finite_difference = false;
  int iter = 0;
  std::vector<double> x_deg;
  double F = 0.0;               // CONMIN's objective
  PropellerCoefficients coefficients;
  std::vector<double> g;        // CONMIN's constraint values (constrained runs; empty otherwise)
};

// One CONMIN iteration of a constrained run, as its observer saw it: the active set IC(1..NAC)
// (1-based; j <= NCON a design constraint, side-constraint rows as `side`), the kind of direction
// (a feasible direction when a constraint is active) and the iterate it reached.
struct ConstrainedIteration {
  int iter = 0;
  std::vector<int> active;        // design constraints in the active set, 1-based
  std::vector<int> side;          // active bounds: -(i+1) lower, +(i+1) upper of variable i
  std::string direction;          // steepest_descent, conjugate, feasible
  double beta = 0.0;              // CNMN05's BETA (feasible directions)
  int violated = 0;               // NVC
  std::vector<double> x_deg;      // after the iteration
  double F = 0.0;
  std::vector<double> g;
};

struct PlyOptimizationResult {
  PlyOptimizationProblem problem;
  std::vector<double> optimum_deg;
  PropellerCoefficients at_start, at_optimum;
  double F_start = 0.0, F_optimum = 0.0;
  int iterations = 0;
  int analyses = 0;             // coupled analyses CONMIN asked for (NCAL(1))
  conmin::TerminationReason reason = conmin::TerminationReason::running;
  std::string termination;      // in words; "analysis failed" after a failed analysis
  std::vector<std::string> termination_messages;
  bool analysis_failed = false;
  std::string failure;          // the analysis' message when it failed
  std::vector<AnalysisCall> calls;
  std::vector<std::vector<double>> path_deg;  // start point and every iterate
  std::string legacy_report;    // CONMIN's printed report at the settings' IPRINT
  std::vector<conmin::Substitution> substitutions;
  // Constrained runs (settings.constraints not empty):
  std::vector<DesignConstraint> constraints;   // resolved bounds
  DesignPoint design_at_optimum;               // responses and g at the optimum
  std::vector<int> active, violated;           // final active / violated constraints, 0-based (Summary)
  std::vector<int> active_side;                // final active bounds
  std::vector<ConstrainedIteration> iterations_log;
  conmin::Verdict verdict;      // settings.check_final_point: the check of the final point (else not_checked)
  std::string stop;             // the stop in plain words (conmin::stop_sentence, with the verdict)
  double objective_quantity() const { return propopt::objective_quantity(problem.objective, at_optimum); }
};

// Runs CONMIN. An AnalysisError of `evaluate` (non-convergence, divergence, NaN) stops the run with
// termination "analysis failed" and the last good design, never a number: the result says so and
// the caller decides the exit code. Throws InputError for an inconsistent problem.
PlyOptimizationResult optimize_plies(const PlyOptimizationProblem& problem, const OptimizationSettings& settings,
                                     const PlyEvaluator& evaluate);

// The same with design constraints (design_constraints.hpp, resolved): NCON = constraints.size(),
// ISC = 0 for every one (none is linear in the ply angles), g from `evaluate`, gradients by
// CONMIN's finite differences as the objective's. With no constraint the run is the one above.
PlyOptimizationResult optimize_plies(const PlyOptimizationProblem& problem, const OptimizationSettings& settings,
                                     const std::vector<DesignConstraint>& constraints, const DesignEvaluator& evaluate);

}  // namespace propopt
