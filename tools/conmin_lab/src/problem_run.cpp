#include "conmin_lab/problem_run.hpp"

#include <atomic>
#include <sstream>
#include <stdexcept>

#include "propopt/base/errors.hpp"
#include "propopt/common/output_text.hpp"
#include "propopt/runtime/interrupt.hpp"

namespace propopt {

conmin::Options conmin_options(const ConminProblem& problem, const ConminRunSettings& settings) {
  conmin::Options options;
  for (const auto& [name, value] : problem.options) {
    try {
      conmin::set_by_name(options, name, value);
    } catch (const std::invalid_argument& e) {
      throw InputError("options." + name + ": " + e.what());
    }
  }
  options.iprint = settings.iprint.value_or(
      problem.options.contains("IPRINT") ? static_cast<int>(problem.option("IPRINT")) : kDefaultIprint);
  options.constants = settings.constants;
  if (problem.option("NSCAL") < 0) options.scal = problem.scale;
  return options;
}

namespace {

// The problem's expressions as conmin's callbacks (objective and constraints; the gradients the
// file supplies, by NFDG).
conmin::Problem callbacks(const ConminProblem& p, const std::function<void()>& on_request) {
  conmin::Problem c;
  c.ndv = static_cast<int>(p.ndv());
  c.ncon = static_cast<int>(p.ncon());
  if (p.has_side_constraints) {
    c.lower = p.lower;
    c.upper = p.upper;
  }
  c.isc = p.isc;
  c.values = [&p, &on_request](std::span<const double> x, double& obj, std::span<double> g) {
    throw_if_interrupted();  // every request: a signal stops the run here (interrupt.hpp)
    if (on_request) on_request();
    const auto e = p.evaluate(x);
    obj = e.obj;
    std::copy(e.g.begin(), e.g.end(), g.begin());
  };
  if (p.nfdg() == 0) return c;
  c.gradient = [&p](std::span<const double> x, std::span<double> df, std::span<double> dg,
                    std::span<const int> wanted) {
    const auto grad = p.objective_gradient(x);
    std::copy(grad.begin(), grad.end(), df.begin());
    const std::size_t n = p.ndv();
    for (const int j : wanted) {
      const auto row = p.constraint_gradient(static_cast<std::size_t>(j), x);
      std::copy(row.begin(), row.end(), dg.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(j) * n));
    }
  };
  return c;
}

}  // namespace

ConminRun run_conmin_problem(const ConminProblem& problem, const ConminRunSettings& settings) {
  conmin::MinimizeSettings ms;
  ms.options = conmin_options(problem, settings);
  ms.record_calls = true;
  propopt_common::OutputText report;
  ms.report = &report;
  ConminRun run;
  run.iprint = ms.options.iprint;
  const int itmax = ms.options.itmax > 0 ? ms.options.itmax : 20;  // CONMIN's default (options.hpp)
  // Requests may come from CONMIN's finite-difference threads at once: counted atomically.
  std::atomic<int> iteration{0};
  std::atomic<long> requests{0};
  const auto& progress = settings.progress;
  ms.observer = [&](const conmin::IterationState& state) {
    run.events.push_back(state);
    iteration = state.iter;
    if (progress) progress(state.iter, itmax, requests.load());
  };
  const std::function<void()> on_request = [&] {
    const long n = ++requests;
    if (progress) progress(iteration.load(), itmax, n);
  };
  try {
    run.summary = conmin::minimize(callbacks(problem, on_request), problem.initial, ms);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("CONMIN rejected the problem: ") + e.what());
  }
  run.report = report.str();
  return run;
}

}  // namespace propopt
