// The result of one ply-angle optimization (optimize_result.hpp).
#include "propopt/studies/optimize/optimize_result.hpp"

#include <cmath>
#include <utility>

#include "propopt/base/errors.hpp"

namespace propopt {
namespace {

// The design at CONMIN's final X: from the log, else analysed now. An analysis that fails here
// turns the run into "analysis failed".
void set_optimum(PlyOptimizationResult& r, conmin::Summary& summary, FinishedRun& run) {
  r.optimum_deg = in_degrees(run.form, summary.x);
  r.design_at_optimum = run.log.find(summary.x);
  r.at_optimum = r.design_at_optimum.coefficients;
  if (std::isfinite(r.at_optimum.CT) || summary.reason == conmin::TerminationReason::analysis_failed) return;
  try {
    r.design_at_optimum = run.evaluate(r.optimum_deg);
    r.at_optimum = r.design_at_optimum.coefficients;
  } catch (const AnalysisError& e) {
    run.log.fail(e.what());
    summary.reason = conmin::TerminationReason::analysis_failed;
  }
}

// How the run ended: CONMIN's counts and reason, or the analysis' failure in words.
void set_termination(PlyOptimizationResult& r, const conmin::Summary& summary, const AnalysisLog& log) {
  r.F_optimum = summary.obj;
  r.iterations = summary.iterations;
  r.analyses = summary.objective_calls;
  r.reason = summary.reason;
  r.analysis_failed = summary.reason == conmin::TerminationReason::analysis_failed;
  r.termination = r.analysis_failed ? std::string("analysis failed") : summary.reason_text;
  r.termination_messages = summary.termination_messages;
  r.failure = log.failure();
  if (r.analysis_failed && r.failure.empty()) r.failure = "CONMIN stopped on a value that is not finite";
}

// Every request CONMIN made, in its order, with the coefficients of the analysis at its x.
std::vector<AnalysisCall> calls_of(const conmin::Summary& summary, const ObjectiveFormulation& form,
                                   const AnalysisLog& log) {
  std::vector<AnalysisCall> calls;
  int call = 0;
  for (const auto& c : summary.calls) {
    AnalysisCall a;
    a.call = ++call;
    a.gradient = c.gradient;
    a.finite_difference = c.finite_difference;
    a.iter = c.iter;
    a.x_deg = in_degrees(form, c.x);
    a.F = c.obj;
    a.coefficients = log.find(c.x).coefficients;
    a.g = c.g;
    calls.push_back(std::move(a));
  }
  return calls;
}

}  // namespace

PlyOptimizationResult result_of(conmin::Summary& summary, FinishedRun run) {
  PlyOptimizationResult r;
  r.problem = run.problem;
  r.verdict = summary.verdict;
  r.stop = conmin::stop_sentence(summary, summary.verdict.kind);
  set_optimum(r, summary, run);
  set_termination(r, summary, run.log);
  r.legacy_report = std::move(run.legacy_report);
  r.substitutions = summary.substitutions;
  for (const auto& it : summary.history) r.path_deg.push_back(in_degrees(run.form, it.x));
  r.calls = calls_of(summary, run.form, run.log);
  if (!summary.calls.empty()) {
    r.F_start = summary.calls.front().obj;
    r.at_start = run.log.find(summary.calls.front().x).coefficients;
  }
  r.constraints = run.constraints;
  r.active = summary.active;
  r.violated = summary.violated;
  r.active_side = summary.active_side;
  r.iterations_log = std::move(run.iterations);
  return r;
}

}  // namespace propopt
