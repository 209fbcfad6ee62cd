// The callback API: drives the reverse-communication Solver with the problem's functions,
// records the call trace and history, stops on non-finite values ("analysis failed"), and
// optionally evaluates the NDV finite-difference points of one gradient concurrently.
#include <cmath>
#include <conmin/minimize.hpp>
#include <stdexcept>
#include <thread>

namespace conmin {

namespace {

bool all_finite(std::span<const double> v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

/// Finite-difference points of one CNMN01 gradient, evaluated concurrently ahead of the
/// requests (see Solver::finite_difference_points). Requests are then served from the cache
/// only when the requested point is bitwise the predicted one.
class FiniteDifferenceCache {
 public:
  void fill(const Problem& p, std::vector<std::vector<double>> points, int threads) {
    points_ = std::move(points);
    const std::size_t count = points_.size();
    obj_.assign(count, 0.);
    g_.assign(count, std::vector<double>(static_cast<std::size_t>(p.ncon), 0.));
    next_ = 0;
    std::vector<std::thread> pool;
    const auto nthreads = static_cast<std::size_t>(threads);
    std::vector<std::exception_ptr> errors(nthreads);
    for (std::size_t t = 0; t < nthreads; ++t) {
      pool.emplace_back([&, t] {
        try {
          for (std::size_t k = t; k < count; k += nthreads) p.values(points_[k], obj_[k], g_[k]);
        } catch (...) {
          errors[t] = std::current_exception();
        }
      });
    }
    for (auto& th : pool) th.join();
    for (auto& e : errors)
      if (e) std::rethrow_exception(e);
  }
  /// Serves the request when x is the next cached point (bitwise).
  bool serve(std::span<const double> x, double& obj, std::vector<double>& g) {
    if (next_ >= points_.size()) return false;
    const auto& p = points_[next_];
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p[i] != x[i] && !(std::isnan(p[i]) && std::isnan(x[i]))) return false;
    obj = obj_[next_];
    g = g_[next_];
    ++next_;
    return true;
  }
  void clear() {
    points_.clear();
    next_ = 0;
  }

 private:
  std::vector<std::vector<double>> points_;
  std::vector<double> obj_;
  std::vector<std::vector<double>> g_;
  std::size_t next_ = 0;
};

}  // namespace

Summary minimize(const Problem& problem, std::vector<double> x0, const MinimizeSettings& settings) {
  if (!problem.values) throw std::invalid_argument("Problem.values (the analysis) is required");
  if (settings.options.nfdg != 0 && !problem.gradient)
    throw std::invalid_argument("Problem.gradient is required when NFDG = 1 or 2");
  ProblemSetup setup{problem.ndv,   problem.ncon,  std::move(x0),
                     problem.lower, problem.upper, problem.isc};
  Solver solver(std::move(setup), settings.options, settings.report);
  solver.keep_history(settings.record_history);
  if (settings.observer) solver.set_observer(settings.observer);
  Summary sum;
  const auto n = static_cast<std::size_t>(problem.ndv);
  const auto m = static_cast<std::size_t>(problem.ncon);
  std::vector<double> g(m), df(n), dg(m * n), wanted_dg;
  FiniteDifferenceCache cache;
  const bool parallel = settings.fd_threads > 1;
  for (Request r = solver.next(); r != Request::finished; r = solver.next()) {
    const auto x = solver.x();
    if (r == Request::evaluate) {
      double obj = 0;
      const bool fd = solver.finite_difference_point();
      if (parallel && fd && solver.finite_difference_index() == 0)
        cache.fill(problem, solver.finite_difference_points(), settings.fd_threads);
      if (!(parallel && fd && cache.serve(x, obj, g))) problem.values(x, obj, g);
      if (!fd) cache.clear();
      if (settings.record_calls)
        sum.calls.push_back({false, {x.begin(), x.end()}, obj, g, fd, solver.iteration()});
      if (fd) ++sum.finite_difference_calls;
      if (!std::isfinite(obj) || !all_finite(g)) {
        solver.abort(TerminationReason::analysis_failed);
        break;
      }
      solver.set_values(obj, g);
    } else {
      ++sum.gradient_requests;
      if (settings.record_calls) {
        const auto cg = solver.g();
        sum.calls.push_back({true,
                             {x.begin(), x.end()},
                             solver.obj(),
                             {cg.begin(), cg.end()},
                             false,
                             solver.iteration()});
      }
      const auto wanted = solver.wanted_constraint_gradients();
      const bool with_constraints = settings.options.nfdg == 1;
      problem.gradient(x, df, dg, with_constraints ? wanted : std::span<const int>{});
      bool ok = all_finite(df);
      if (with_constraints) {
        wanted_dg.assign(wanted.size() * n, 0.);
        for (std::size_t k = 0; k < wanted.size(); ++k)
          for (std::size_t i = 0; i < n; ++i)
            wanted_dg[k * n + i] = dg[static_cast<std::size_t>(wanted[k]) * n + i];
        ok = ok && all_finite(wanted_dg);
      } else {
        wanted_dg.clear();
      }
      if (!ok) {
        solver.abort(TerminationReason::analysis_failed);
        break;
      }
      solver.set_gradient(df, wanted_dg);
    }
  }
  read_final_state(solver, sum);
  if (settings.check_final_point) check_final_point(problem, sum);
  return sum;
}

void read_final_state(const Solver& solver, Summary& sum) {
  sum.reason = solver.reason();
  sum.reason_text = to_string(sum.reason);
  sum.termination_messages = solver.termination_messages();
  sum.x.assign(solver.x().begin(), solver.x().end());
  sum.obj = solver.obj();
  sum.g.assign(solver.g().begin(), solver.g().end());
  sum.active = solver.active_constraints();
  sum.violated = solver.violated_constraints();
  sum.active_side = solver.active_side_constraints();
  sum.iterations = solver.iteration();
  sum.objective_calls = solver.objective_calls();
  sum.gradient_calls = solver.gradient_calls();
  sum.history = solver.history();
  sum.substitutions = solver.substitutions();
  sum.effective_options = solver.effective_options();
}

}  // namespace conmin
