// The set-up of one ply-angle optimization (optimize_setup.hpp).
#include "propopt/studies/optimize/optimize_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/runtime/interrupt.hpp"

namespace propopt {
namespace {

std::string key_of(std::span<const double> x) {
  std::string k(x.size() * sizeof(double), '\0');
  std::memcpy(k.data(), x.data(), k.size());
  return k;
}

int fd_thread_count(const OptimizationSettings& s, std::size_t variables) {
  if (s.fd_threads > 0) return s.fd_threads;
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  return static_cast<int>(std::min<std::size_t>(variables, hw));
}

}  // namespace

void AnalysisLog::store(std::span<const double> x, const DesignPoint& c) {
  std::lock_guard lock(mutex_);
  log_[key_of(x)] = c;
}

DesignPoint AnalysisLog::find(std::span<const double> x) const {
  std::lock_guard lock(mutex_);
  const auto it = log_.find(key_of(x));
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

void AnalysisLog::fail(const std::string& message) {
  std::lock_guard lock(mutex_);
  if (failure_.empty()) failure_ = message;
}

std::string AnalysisLog::failure() const {
  std::lock_guard lock(mutex_);
  return failure_;
}

void validate_problem(const PlyOptimizationProblem& p) {
  if (p.variables.empty()) throw InputError("the laminate has no free ply angle to optimize (use theta, theta1, ...)");
  if (p.start_deg.size() != p.variables.size())
    throw InputError("the start has " + std::to_string(p.start_deg.size()) + " angles for " +
                     std::to_string(p.variables.size()) + " variables");
  if (!(p.lower_deg < p.upper_deg)) throw InputError("the side constraints need lower < upper");
  for (double a : p.start_deg)
    if (!(a >= p.lower_deg && a <= p.upper_deg))
      throw InputError("start angle " + number_text(a) + " is outside the side constraints");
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

conmin::Problem conmin_problem_of(const PlyOptimizationProblem& problem, const ObjectiveFormulation& form,
                                  const std::vector<DesignConstraint>& constraints, const DesignEvaluator& evaluate,
                                  AnalysisLog& log) {
  conmin::Problem cp;
  cp.ndv = static_cast<int>(problem.variables.size());
  cp.ncon = static_cast<int>(constraints.size());
  cp.isc.assign(constraints.size(), 0);  // none is linear in the ply angles
  cp.lower.assign(problem.variables.size(), to_variable_unit(form, problem.lower_deg));
  cp.upper.assign(problem.variables.size(), to_variable_unit(form, problem.upper_deg));
  // F(x): thread-safe (the evaluator is const and the log locks); a failed analysis becomes NaN,
  // which makes CONMIN stop with "analysis failed" and keep the last good design.
  cp.values = [&problem, &form, &constraints, &evaluate, &log](std::span<const double> x, double& obj,
                                                                std::span<double> g) {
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
  return cp;
}

conmin::MinimizeSettings minimize_settings_of(const OptimizationSettings& settings, std::size_t variables,
                                              std::ostream& report) {
  conmin::MinimizeSettings ms;
  ms.options = settings.conmin;
  ms.options.nfdg = 0;
  if (ms.options.iprint == 0) ms.options.iprint = settings.report_iprint;
  ms.report = &report;
  ms.record_calls = true;
  ms.fd_threads = fd_thread_count(settings, variables);
  return ms;
}

}  // namespace propopt
