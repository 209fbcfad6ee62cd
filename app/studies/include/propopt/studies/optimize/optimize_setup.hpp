// The set-up of one ply-angle optimization (optimize.hpp): the checks of the problem, CONMIN's
// problem with F(x) and g(x) from the coupled analysis, and CONMIN's settings. Internal to
// optimize_plies.
#pragma once

#include <map>
#include <mutex>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "propopt/studies/optimize/optimize.hpp"

namespace propopt {

// Every analysis of a run, keyed by the exact bits of x. CONMIN may evaluate in parallel threads;
// the history is put back in CONMIN's call order afterwards from the recorded calls.
class AnalysisLog {
 public:
  void store(std::span<const double> x, const DesignPoint& c);
  // The analysis at exactly x, else at the logged point nearest to x within round-off (CONMIN may
  // rebuild its final X as X + ALPHA S with different last bits), else NaN coefficients.
  DesignPoint find(std::span<const double> x) const;
  // The first failure's message (later ones are consequences of it).
  void fail(const std::string& message);
  std::string failure() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, DesignPoint> log_;
  std::string failure_;
};

// Throws InputError for a problem CONMIN cannot start from (no variable, a start off the bounds).
void validate_problem(const PlyOptimizationProblem& p);

// Ply angles in degrees from CONMIN's variables in the formulation's unit, and back.
std::vector<double> in_degrees(const ObjectiveFormulation& f, std::span<const double> x);
std::vector<double> in_variable_unit(const ObjectiveFormulation& f, const std::vector<double>& deg);

// CONMIN's problem: the ply angles within the side constraints, F(x) the objective of the
// analysis and g(x) the design constraints (ISC = 0: none is linear in the angles). Every
// analysis goes into `log`; a failed one becomes NaN, which stops CONMIN with "analysis failed".
// The problem refers to all its arguments: they must outlive it.
conmin::Problem conmin_problem_of(const PlyOptimizationProblem& problem, const ObjectiveFormulation& form,
                                  const std::vector<DesignConstraint>& constraints, const DesignEvaluator& evaluate,
                                  AnalysisLog& log);

// CONMIN's settings: the case's controls with its own gradients (NFDG = 0), the legacy report into
// `report` at the settings' IPRINT, every call recorded, the finite-difference threads.
conmin::MinimizeSettings minimize_settings_of(const OptimizationSettings& settings, std::size_t variables,
                                              std::ostream& report);

}  // namespace propopt
