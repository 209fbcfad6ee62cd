// The result of one ply-angle optimization (optimize.hpp's PlyOptimizationResult) from CONMIN's
// summary and the log of the run's analyses. Internal to optimize_plies.
#pragma once

#include <string>
#include <vector>

#include "propopt/studies/optimize/optimize.hpp"
#include "propopt/studies/optimize/optimize_setup.hpp"

namespace propopt {

// What the run produced besides CONMIN's summary.
struct FinishedRun {
  const PlyOptimizationProblem& problem;
  const ObjectiveFormulation& form;
  const std::vector<DesignConstraint>& constraints;
  const DesignEvaluator& evaluate;  // analyses the final design when CONMIN did not
  AnalysisLog& log;
  std::string legacy_report;
  std::vector<ConstrainedIteration> iterations;
};

// The result in degrees with the coefficients of each call. A final design CONMIN never analysed
// is analysed here (not counted in CONMIN's analyses); if that analysis fails, so does the run.
PlyOptimizationResult result_of(conmin::Summary& summary, FinishedRun run);

}  // namespace propopt
