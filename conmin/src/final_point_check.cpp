// The verdict of a finished run in the library's own terms: the run's tolerances (CTMIN, CTLMIN),
// the stop in plain words, and the first-order check of the final point with the problem's
// functions (conmin/verdict.hpp). Read-only: called after the run, never inside it.
#include <cmath>
#include <conmin/minimize.hpp>
#include <conmin/verdict.hpp>
#include <cstdio>
#include <stdexcept>

namespace conmin {

namespace {

std::string short_number(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// The gradients the run's NFDG supplies (df, and with NFDG = 1 every constraint row), into p.
void supplied_gradients(const Problem& problem, int nfdg, PointDerivatives& p) {
  if (nfdg == 0 || !problem.gradient) return;
  const auto n = static_cast<std::size_t>(problem.ndv), m = static_cast<std::size_t>(problem.ncon);
  std::vector<double> df(n), dg(m * n);
  std::vector<int> all(nfdg == 1 ? m : 0);
  for (std::size_t j = 0; j < all.size(); ++j) all[j] = static_cast<int>(j);
  problem.gradient(p.x, df, dg, all);
  p.df = df;
  for (std::size_t j = 0; j < all.size(); ++j) p.dg[j].assign(dg.begin() + static_cast<std::ptrdiff_t>(j * n),
                                                             dg.begin() + static_cast<std::ptrdiff_t>((j + 1) * n));
}

}  // namespace

VerdictTolerances tolerances_of_run(const Options& effective) {
  VerdictTolerances tol;
  if (effective.ctmin != 0) tol.feasibility = std::abs(effective.ctmin);
  if (effective.ctlmin != 0) tol.feasibility_linear = std::abs(effective.ctlmin);
  return tol;
}

std::string constraint_label(int index, const std::vector<std::string>& names) {
  const std::string g = "g" + std::to_string(index + 1);
  const auto i = static_cast<std::size_t>(index);
  return i < names.size() && !names[i].empty() && names[i] != g ? g + " (" + names[i] + ")" : g;
}

std::string stop_sentence(const Summary& s, VerdictKind kind) {
  const auto& o = s.effective_options;
  std::string why;
  switch (s.reason) {
    case TerminationReason::iteration_limit:
      why = "the iteration limit ITMAX = " + std::to_string(o.itmax) + " was reached";
      break;
    case TerminationReason::relative_change:
      why = "the relative objective change |1 - f(k-1)/f(k)| stayed below DELFUN = " + short_number(o.delfun) +
            " for ITRM = " + std::to_string(o.itrm) + " iterations";
      break;
    case TerminationReason::absolute_change:
      why = "the objective change |f(k) - f(k-1)| stayed below DABFUN = " + short_number(o.dabfun) + " for ITRM = " +
            std::to_string(o.itrm) + " iterations";
      break;
    case TerminationReason::infeasible_limit:
      why = "10 consecutive iterations (NFEASCT) produced no feasible design";
      break;
    default:
      why = s.reason_text;
  }
  const bool slow_change =
      s.reason == TerminationReason::relative_change || s.reason == TerminationReason::absolute_change;
  if (kind == VerdictKind::kkt_point && slow_change) return "converged: " + why + ", at a KKT point";
  return "stopped because " + why;
}

void check_final_point(const Problem& problem, Summary& s) {
  PointDerivatives p;
  p.x = s.x;
  p.g.assign(static_cast<std::size_t>(problem.ncon), 0.0);
  problem.values(p.x, p.f, p.g);
  p.lower = problem.lower, p.upper = problem.upper;
  for (std::size_t j = 0; j < p.g.size(); ++j) p.linear.push_back(j < problem.isc.size() && problem.isc[j] > 0);
  const auto values = [&problem](std::span<const double> x, double& f, std::span<double> g) { problem.values(x, f, g); };
  try {
    central_difference_gradients(values, p.x, problem.ncon, p.df, p.dg);
    supplied_gradients(problem, s.effective_options.nfdg, p);
  } catch (const std::runtime_error& e) {
    s.verdict = {};
    s.verdict.text = std::string("not checked: ") + e.what();
    return;
  }
  s.verdict = first_order_verdict(p, tolerances_of_run(s.effective_options));
}

}  // namespace conmin
