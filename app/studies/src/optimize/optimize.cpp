// One ply-angle optimization (optimize.hpp): set up CONMIN on the coupled analysis
// (optimize_setup.hpp), record a constrained run's iterations (optimize_observer.hpp), run it, and
// make the result from its summary (optimize_result.hpp).
#include "propopt/studies/optimize/optimize.hpp"

#include <stdexcept>

#include "propopt/base/errors.hpp"
#include "propopt/common/output_text.hpp"
#include "propopt/studies/optimize/optimize_observer.hpp"
#include "propopt/studies/optimize/optimize_result.hpp"
#include "propopt/studies/optimize/optimize_setup.hpp"

namespace propopt {

PlyOptimizationResult optimize_plies(const PlyOptimizationProblem& problem, const OptimizationSettings& settings,
                                     const PlyEvaluator& evaluate) {
  return optimize_plies(problem, settings, {}, [&evaluate](std::span<const double> x) {
    DesignPoint d;
    d.coefficients = evaluate(x);
    return d;
  });
}

PlyOptimizationResult optimize_plies(const PlyOptimizationProblem& problem, const OptimizationSettings& settings,
                                     const std::vector<DesignConstraint>& constraints, const DesignEvaluator& evaluate) {
  validate_problem(problem);
  const ObjectiveFormulation& form = settings.formulation;
  AnalysisLog log;
  const conmin::Problem cp = conmin_problem_of(problem, form, constraints, evaluate, log);
  propopt_common::OutputText report;
  conmin::MinimizeSettings ms = minimize_settings_of(settings, problem.variables.size(), report);
  // Constrained runs only: an unconstrained run is left exactly as before, without an observer.
  IterationRecorder recorder(form, cp.ncon);
  if (!constraints.empty()) ms.observer = [&recorder](const conmin::IterationState& st) { recorder.see(st); };

  conmin::Summary summary;
  try {
    summary = conmin::minimize(cp, in_variable_unit(form, problem.start_deg), ms);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("CONMIN set-up: ") + e.what());
  }
  if (settings.check_final_point && summary.reason != conmin::TerminationReason::analysis_failed)
    conmin::check_final_point(cp, summary);  // after the run: its analyses are not in summary.calls

  return result_of(summary, {problem, form, constraints, evaluate, log, report.str(), recorder.take()});
}

}  // namespace propopt
