// Two constrained problems large enough that CONMIN's own work (the direction subproblem CNMN05/
// CNMN08 and the line search) dominates, with analytic gradients (NFDG = 1) and coefficients from
// integer formulas, so that any implementation in any language evaluates them to the same bits
// (every sum is taken in index order, one operation at a time).
//
//   linear:    NDV = 100, NCON = 50 linear constraints (ISC = 1), bounds -1 <= x_i <= 2.5;
//              f = sum_i w_i (x_i - t_i)^2,  g_j = (sum_i a_ji x_i) / b_j - 1 <= 0,
//              w_i = 1 + (i mod 4), t_i = 1 + 0.25 ((3 i) mod 8),
//              a_ji = (((7 i^2 + 13 j^2 + 31 i j + 17) mod 101) + 1) / 10100, plus 1 when
//              i = 2j-1 or 2j (constraint j mainly limits one pair of variables),
//              b_j = (1 + 0.01 (j mod 10)) sum_i a_ji,  x0 = 0.5.
//              With DELFUN = 1e-7, DABFUN = 1e-9: 35 iterations, 100 requests; from
//              iteration 19 on, all 50 constraints are active (the subproblem has 51 rows).
//   quadratic: NDV = 20, NCON = 10 non-linear constraints (ISC = 0), bounds -5 <= x_i <= 5;
//              f as above with w_i = 1 + (i mod 3), t_i = 2 + 0.5 (i mod 5),
//              g_j = (sum_i q_ji (x_i - c_ji)^2) / r_j - 1 <= 0,
//              q_ji = (((5 i + 3 j^2 + i j) mod 11) + 1) / 11, c_ji = 0.1 ((i + 2 j) mod 5),
//              r_j = 20 + 2 j,  x0 = 0.5.  With DELFUN = 1e-7, DABFUN = 1e-9: 14 iterations.
// Indices i, j are 1-based in the formulas (as in a Fortran driver of the same problems).
#pragma once

#include <conmin/solver.hpp>
#include <cstddef>
#include <span>
#include <vector>

namespace conmin_bench {

struct LargeProblem {
  int ndv = 0;
  int ncon = 0;
  bool linear = false;
  std::vector<double> x0, lower, upper, w, t;
  std::vector<int> isc;
  std::vector<double> coef;    // a_ji (linear) or q_ji (quadratic), row-major NCON x NDV
  std::vector<double> centre;  // c_ji (quadratic), row-major NCON x NDV
  std::vector<double> scale;   // b_j or r_j

  /// OBJ and G(1..NCON) at x.
  double values(std::span<const double> x, std::span<double> g) const {
    const auto n = static_cast<std::size_t>(ndv);
    double f = 0.;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = x[i] - t[i];
      const double wd = w[i] * d;
      f = f + wd * d;
    }
    // The problem kind is tested once per constraint, not once per term, so that the cost of
    // the evaluation does not depend on whether the compiler unswitches the inner loop.
    for (std::size_t j = 0; j < static_cast<std::size_t>(ncon); ++j) {
      double sum = 0.;
      if (linear) {
        for (std::size_t i = 0; i < n; ++i) sum = sum + coef[j * n + i] * x[i];
      } else {
        for (std::size_t i = 0; i < n; ++i) {
          const double d = x[i] - centre[j * n + i];
          const double qd = coef[j * n + i] * d;
          sum = sum + qd * d;
        }
      }
      g[j] = sum / scale[j] - 1.;
    }
    return f;
  }

  /// DF at x.
  void objective_gradient(std::span<const double> x, std::span<double> df) const {
    for (std::size_t i = 0; i < static_cast<std::size_t>(ndv); ++i) {
      const double d = x[i] - t[i];
      df[i] = 2. * w[i] * d;
    }
  }

  /// The gradient of constraint j (0-based) at x.
  void constraint_gradient(std::span<const double> x, std::size_t j,
                           std::span<double> dgj) const {
    const auto n = static_cast<std::size_t>(ndv);
    if (linear) {
      for (std::size_t i = 0; i < n; ++i) dgj[i] = coef[j * n + i] / scale[j];
      return;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double d = x[i] - centre[j * n + i];
      dgj[i] = 2. * coef[j * n + i] * d / scale[j];
    }
  }

  /// DF at x, and the gradients of the constraints in `wanted` (0-based), gradient k in
  /// dg[k*NDV, (k+1)*NDV).
  void gradient(std::span<const double> x, std::span<double> df, std::span<const int> wanted,
                std::span<double> dg) const {
    const auto n = static_cast<std::size_t>(ndv);
    objective_gradient(x, df);
    for (std::size_t k = 0; k < wanted.size(); ++k)
      constraint_gradient(x, static_cast<std::size_t>(wanted[k]), dg.subspan(k * n, n));
  }
};

/// Sizes, x0 = 0.5, the bounds [lower, upper] on every variable and ISC.
inline LargeProblem sized(int ndv, int ncon, bool linear, double lower, double upper) {
  LargeProblem p;
  p.ndv = ndv;
  p.ncon = ncon;
  p.linear = linear;
  const auto n = static_cast<std::size_t>(ndv);
  p.x0.assign(n, 0.5);
  p.lower.assign(n, lower);
  p.upper.assign(n, upper);
  p.isc.assign(static_cast<std::size_t>(ncon), linear ? 1 : 0);
  return p;
}

inline LargeProblem linear_problem() {
  LargeProblem p = sized(100, 50, true, -1., 2.5);
  for (long i = 1; i <= p.ndv; ++i) {
    p.w.push_back(1. + static_cast<double>(i % 4));
    p.t.push_back(1. + 0.25 * static_cast<double>((3 * i) % 8));
  }
  for (long j = 1; j <= p.ncon; ++j) {
    double sum = 0.;
    for (long i = 1; i <= p.ndv; ++i) {
      const long h = (7 * i * i + 13 * j * j + 31 * i * j + 17) % 101;
      double a = static_cast<double>(h + 1) / 10100.;
      if ((i + 1) / 2 == j) a = a + 1.;  // constraint j mainly limits x_{2j-1} + x_{2j}
      p.coef.push_back(a);
      sum = sum + a;
    }
    p.scale.push_back((1. + 0.01 * static_cast<double>(j % 10)) * sum);
  }
  return p;
}

inline LargeProblem quadratic_problem() {
  LargeProblem p = sized(20, 10, false, -5., 5.);
  for (long i = 1; i <= p.ndv; ++i) {
    p.w.push_back(1. + static_cast<double>(i % 3));
    p.t.push_back(2. + 0.5 * static_cast<double>(i % 5));
  }
  for (long j = 1; j <= p.ncon; ++j) {
    for (long i = 1; i <= p.ndv; ++i) {
      p.coef.push_back(static_cast<double>((5 * i + 3 * j * j + i * j) % 11 + 1) / 11.);
      p.centre.push_back(0.1 * static_cast<double>((i + 2 * j) % 5));
    }
    p.scale.push_back(20. + 2. * static_cast<double>(j));
  }
  return p;
}

/// The controls of both benchmark runs: analytic gradients, tight convergence tolerances, all
/// else the legacy defaults (N1..N5 derived: N3 = NCON + 2 NDV + 1).
inline conmin::Options benchmark_options() {
  conmin::Options o;
  o.nfdg = 1;
  o.itmax = 100;
  o.delfun = 1e-7;
  o.dabfun = 1e-9;
  return o;
}

struct RunResult {
  int iterations = 0;
  int requests = 0;
  double obj = 0;
};

/// The caller's side of the reverse-communication loop, as a legacy program writes it: answer
/// each request until the solver has finished, computing G, DF and the constraint gradients
/// straight into the solver's arrays (as the legacy caller writes into CONMIN's). `observe(
/// request, solver)` sees every request before it is answered (a no-op in the benchmark).
template <class Observer>
RunResult run_reverse_loop(const LargeProblem& p, const conmin::Options& options,
                           Observer&& observe) {
  conmin::Solver solver({p.ndv, p.ncon, p.x0, p.lower, p.upper, p.isc}, options);
  solver.keep_history(false);  // a legacy caller keeps no history either
  RunResult r;
  for (auto request = solver.next(); request != conmin::Request::finished;
       request = solver.next()) {
    ++r.requests;
    observe(request, solver);
    if (request == conmin::Request::evaluate) {
      solver.set_values_in_place(p.values(solver.x(), solver.values_target()));
    } else {
      p.objective_gradient(solver.x(), solver.gradient_target());
      const auto wanted = solver.wanted_constraint_gradients();
      for (std::size_t k = 0; k < wanted.size(); ++k)
        p.constraint_gradient(solver.x(), static_cast<std::size_t>(wanted[k]),
                              solver.constraint_gradient_target(k));
      solver.set_gradient_in_place();
    }
  }
  r.iterations = solver.iteration();
  r.obj = solver.obj();
  return r;
}

/// The same loop answering through copies (set_values(obj, g), set_gradient(df, dg)) from the
/// caller's own arrays: the other half of the public interface, for comparison.
template <class Observer>
RunResult run_reverse_loop_copying(const LargeProblem& p, const conmin::Options& options,
                                   Observer&& observe) {
  conmin::Solver solver({p.ndv, p.ncon, p.x0, p.lower, p.upper, p.isc}, options);
  solver.keep_history(false);
  std::vector<double> g(static_cast<std::size_t>(p.ncon));
  std::vector<double> df(static_cast<std::size_t>(p.ndv));
  std::vector<double> dg(static_cast<std::size_t>(p.ncon) * static_cast<std::size_t>(p.ndv));
  RunResult r;
  for (auto request = solver.next(); request != conmin::Request::finished;
       request = solver.next()) {
    ++r.requests;
    observe(request, solver);
    if (request == conmin::Request::evaluate) {
      const double f = p.values(solver.x(), g);
      solver.set_values(f, g);
    } else {
      const auto wanted = solver.wanted_constraint_gradients();
      const std::span<double> used(dg.data(), wanted.size() * static_cast<std::size_t>(p.ndv));
      p.gradient(solver.x(), df, wanted, used);
      solver.set_gradient(df, used);
    }
  }
  r.iterations = solver.iteration();
  r.obj = solver.obj();
  return r;
}

}  // namespace conmin_bench
