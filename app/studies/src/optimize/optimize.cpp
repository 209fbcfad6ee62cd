#include "propopt/studies/optimize/optimize.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/common/output_text.hpp"
#include "propopt/runtime/interrupt.hpp"

namespace propopt {
namespace {

// Coefficients of every analysis, keyed by the exact bits of x (CONMIN may evaluate in parallel
// threads; the history is put back in CONMIN's call order afterwards from the recorded calls).
class AnalysisLog {
 public:
  void store(std::span<const double> x, const DesignPoint& c) {
    std::lock_guard lock(mutex_);
    log_[key(x)] = c;
  }
  // The analysis at exactly x, else at the logged point nearest to x within round-off (CONMIN may
  // rebuild its final X as X + ALPHA S with different last bits), else NaN.
  DesignPoint find(std::span<const double> x) const {
    std::lock_guard lock(mutex_);
    const auto it = log_.find(key(x));
    if (it != log_.end()) return it->second;
    double best_distance = std::numeric_limits<double>::infinity();
    DesignPoint best;
    best.coefficients = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                         std::numeric_limits<double>::quiet_NaN()};
    for (const auto& [k, c] : log_) {
      std::vector<double> y(x.size());
      std::memcpy(y.data(), k.data(), k.size());
      double d = 0.0, scale = 1.0;
      for (std::size_t i = 0; i < x.size(); ++i) {
        d = std::max(d, std::abs(y[i] - x[i]));
        scale = std::max(scale, std::abs(x[i]));
      }
      if (d < best_distance && d <= 1e-9 * scale) {
        best_distance = d;
        best = c;
      }
    }
    return best;
  }
  void fail(const std::string& message) {
    std::lock_guard lock(mutex_);
    if (failure_.empty()) failure_ = message;
  }
  std::string failure() const {
    std::lock_guard lock(mutex_);
    return failure_;
  }

 private:
  static std::string key(std::span<const double> x) {
    std::string k(x.size() * sizeof(double), '\0');
    std::memcpy(k.data(), x.data(), k.size());
    return k;
  }
  mutable std::mutex mutex_;
  std::map<std::string, DesignPoint> log_;
  std::string failure_;
};

void validate(const PlyOptimizationProblem& p) {
  if (p.variables.empty()) throw InputError("the laminate has no free ply angle to optimize (use theta, theta1, ...)");
  if (p.start_deg.size() != p.variables.size())
    throw InputError("the start has " + std::to_string(p.start_deg.size()) + " angles for " +
                     std::to_string(p.variables.size()) + " variables");
  if (!(p.lower_deg < p.upper_deg)) throw InputError("the side constraints need lower < upper");
  for (double a : p.start_deg)
    if (!(a >= p.lower_deg && a <= p.upper_deg)) throw InputError("start angle " + number_text(a) + " is outside the side constraints");
}

std::vector<double> in_degrees(const ObjectiveFormulation& f, std::span<const double> x) {
  std::vector<double> deg(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) deg[i] = to_degrees(f, x[i]);
  return deg;
}

std::vector<double> in_variable_unit(const ObjectiveFormulation& f, const std::vector<double>& deg) {
  std::vector<double> x(deg.size());
  for (std::size_t i = 0; i < deg.size(); ++i) x[i] = to_variable_unit(f, deg[i]);
  return x;
}

int fd_thread_count(const OptimizationSettings& s, std::size_t variables) {
  if (s.fd_threads > 0) return s.fd_threads;
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  return static_cast<int>(std::min<std::size_t>(variables, hw));
}

const char* direction_name(conmin::DirectionKind k) {
  switch (k) {
    case conmin::DirectionKind::steepest_descent: return "steepest_descent";
    case conmin::DirectionKind::conjugate: return "conjugate";
    case conmin::DirectionKind::feasible: return "feasible";
    case conmin::DirectionKind::none: break;
  }
  return "none";
}

}  // namespace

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
  validate(problem);
  const ObjectiveFormulation& form = settings.formulation;
  const auto n = static_cast<int>(problem.variables.size());
  AnalysisLog log;

  conmin::Problem cp;
  cp.ndv = n;
  cp.ncon = static_cast<int>(constraints.size());
  cp.isc.assign(constraints.size(), 0);  // none is linear in the ply angles
  cp.lower.assign(problem.variables.size(), to_variable_unit(form, problem.lower_deg));
  cp.upper.assign(problem.variables.size(), to_variable_unit(form, problem.upper_deg));
  // F(x): thread-safe (the evaluator is const and the log locks); a failed analysis becomes NaN,
  // which makes CONMIN stop with "analysis failed" and keep the last good design.
  cp.values = [&](std::span<const double> x, double& obj, std::span<double> g) {
    throw_if_interrupted();  // every analysis: a signal stops the optimization here (interrupt.hpp)
    try {
      const DesignPoint d = evaluate(in_degrees(form, x));
      log.store(x, d);
      obj = conmin_objective(problem.objective, form, d.coefficients);
      for (std::size_t j = 0; j < g.size(); ++j) g[j] = d.g.at(j);
      // A non-finite value stops CONMIN ("analysis failed"): the reason is said, never left empty.
      if (!std::isfinite(obj)) log.fail("the objective is not finite (" + number_text(obj) + ")");
      for (std::size_t j = 0; j < g.size(); ++j)
        if (!std::isfinite(g[j]))
          log.fail("design constraint g" + std::to_string(j + 1) + " (" + constraints[j].name() + ") is not finite (" +
                   number_text(g[j]) + ")");
    } catch (const AnalysisError& e) {
      log.fail(e.what());
      obj = std::numeric_limits<double>::quiet_NaN();
      for (double& gj : g) gj = std::numeric_limits<double>::quiet_NaN();
    }
  };

  conmin::MinimizeSettings ms;
  ms.options = settings.conmin;
  ms.options.nfdg = 0;
  if (ms.options.iprint == 0) ms.options.iprint = settings.report_iprint;
  propopt_common::OutputText report;
  ms.report = &report;
  ms.record_calls = true;
  ms.fd_threads = fd_thread_count(settings, problem.variables.size());
  // The active set and the direction of each iteration, from the read-only observer (constrained
  // runs only: an unconstrained run is left exactly as before).
  std::vector<ConstrainedIteration> iterations;
  ConstrainedIteration current;
  if (!constraints.empty())
    ms.observer = [&](const conmin::IterationState& st) {
      if (st.event == conmin::SolverEvent::direction) {
        current = {};
        current.iter = st.iter;
        for (int j : st.active)
          if (j <= cp.ncon) current.active.push_back(j);
        current.side = st.side;
        current.direction = direction_name(st.direction_kind);
        current.beta = st.beta;
        current.violated = st.violated;
      } else if (st.event == conmin::SolverEvent::iteration) {
        current.iter = st.iter;
        current.x_deg = in_degrees(form, st.x);
        current.F = st.obj;
        current.g = st.g;
        iterations.push_back(current);
        current = {};
      }
    };

  conmin::Summary summary;
  try {
    summary = conmin::minimize(cp, in_variable_unit(form, problem.start_deg), ms);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("CONMIN set-up: ") + e.what());
  }

  if (settings.check_final_point && summary.reason != conmin::TerminationReason::analysis_failed)
    conmin::check_final_point(cp, summary);  // after the run: its analyses are not in summary.calls

  PlyOptimizationResult r;
  r.problem = problem;
  r.verdict = summary.verdict;
  r.stop = conmin::stop_sentence(summary, summary.verdict.kind);
  r.optimum_deg = in_degrees(form, summary.x);
  r.design_at_optimum = log.find(summary.x);
  r.at_optimum = r.design_at_optimum.coefficients;
  if (!std::isfinite(r.at_optimum.CT) && summary.reason != conmin::TerminationReason::analysis_failed) {
    // Not one of the points CONMIN had analysed: analyse the final design itself (not counted in
    // CONMIN's analyses).
    try {
      r.design_at_optimum = evaluate(in_degrees(form, summary.x));
      r.at_optimum = r.design_at_optimum.coefficients;
    } catch (const AnalysisError& e) {
      log.fail(e.what());
      summary.reason = conmin::TerminationReason::analysis_failed;
    }
  }
  r.F_optimum = summary.obj;
  r.iterations = summary.iterations;
  r.analyses = summary.objective_calls;
  r.reason = summary.reason;
  r.analysis_failed = summary.reason == conmin::TerminationReason::analysis_failed;
  r.termination = r.analysis_failed ? std::string("analysis failed") : summary.reason_text;
  r.termination_messages = summary.termination_messages;
  r.failure = log.failure();
  if (r.analysis_failed && r.failure.empty()) r.failure = "CONMIN stopped on a value that is not finite";
  r.legacy_report = report.str();
  r.substitutions = summary.substitutions;
  for (const auto& it : summary.history) r.path_deg.push_back(in_degrees(form, it.x));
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
    r.calls.push_back(std::move(a));
  }
  if (!summary.calls.empty()) {
    r.F_start = summary.calls.front().obj;
    r.at_start = log.find(summary.calls.front().x).coefficients;
  }
  r.constraints = constraints;
  r.active = summary.active;
  r.violated = summary.violated;
  r.active_side = summary.active_side;
  r.iterations_log = std::move(iterations);
  return r;
}

}  // namespace propopt
