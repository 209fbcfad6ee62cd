// The verdict of a `propopt conmin` run: the first-order check (conmin/verdict.hpp) at the final
// point with the problem file's functions, the supplied gradients checked against central
// differences, and the stop reason said honestly ("stopped because ..." unless the check agrees
// that the point is an optimum). The extra evaluations are made after the run, outside CONMIN's
// call sequence, and are never recorded in trace.csv.
#pragma once

#include <conmin/conmin.hpp>
#include <conmin/verdict.hpp>

#include <nlohmann/json.hpp>

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "conmin_lab/problem.hpp"

namespace propopt {

struct ConminVerdict {
  conmin::Verdict verdict;                        // on the supplied gradients where given
  std::string gradients_used;                     // "supplied", "central differences", "mixed"
  std::vector<conmin::GradientMismatch> wrong_gradient;  // supplied vs central, worst first
  std::string stop;                               // "stopped because ..." / "converged: ..."
  std::string headline;                           // the one-line answer for the terminal
  bool checked = true;                            // false: a function was NaN/Inf near the point
  conmin::PointDerivatives point;                 // what was checked (x, f, g and the gradients used)
  conmin::VerdictTolerances tolerances;           // the run's own (CTMIN, CTLMIN)
  std::vector<std::string> constraint_names;      // the problem's (for the labels), or empty
  // The one rule for success (conmin::Summary::success): the verdict is a KKT point.
  bool success() const { return verdict.kind == conmin::VerdictKind::kkt_point; }
};

// The supplied part of derivatives_at's answer, as conmin::compare_gradients takes it: df when the
// objective has a gradient expression (else empty), each constraint's gradient where it has one.
struct SuppliedGradients {
  std::vector<double> df;
  std::vector<std::vector<double>> dg;
};

// The functions the verdict checks: a problem file's expressions (verdict_functions) or another
// caller's, e.g. the Python package's callables (python/src/conmin_verdict.cpp).
struct VerdictFunctions {
  std::vector<std::string> variable_names;  // NDV entries, for the messages
  std::vector<std::string> constraint_names;  // NCON entries or empty (g1, g2, ...)
  std::size_t ncon = 0;
  std::vector<bool> linear;                 // ISC > 0 per constraint (tolerance CTLMIN), or empty
  std::vector<double> lower, upper;         // VLB, VUB, or both empty (NSIDE = 0)
  std::function<ConminEvaluation(std::span<const double>)> evaluate;
  // The supplied gradients at x, shaped as SuppliedGradients: df only when objective_gradient,
  // dg[j] only when constraint_gradient[j] (ncon flags), empty otherwise.
  std::function<SuppliedGradients(std::span<const double>)> supplied;
  bool objective_gradient = false;
  std::vector<bool> constraint_gradient;
};
VerdictFunctions verdict_functions(const ConminProblem& problem);  // refers to `problem`

// The derivatives at x: supplied expressions where the file has them, central differences
// otherwise (`central` receives the central differences of every function, for the comparison).
conmin::PointDerivatives derivatives_at(const ConminProblem& problem, const std::vector<double>& x,
                                        conmin::PointDerivatives* central = nullptr);
conmin::PointDerivatives derivatives_at(const VerdictFunctions& functions, const std::vector<double>& x,
                                        conmin::PointDerivatives* central = nullptr);

SuppliedGradients supplied_gradients(const ConminProblem& problem, const conmin::PointDerivatives& point);

// The check at the run's final point, with the run's own feasibility tolerances (CTMIN for a
// non-linear constraint, CTLMIN for a linear one: conmin::tolerances_of_run). The stop sentence is
// conmin::stop_sentence's, the words of the library, the C API and Python.
ConminVerdict conmin_verdict(const ConminProblem& problem, const conmin::Summary& summary);
ConminVerdict conmin_verdict(const VerdictFunctions& functions, const conmin::Summary& summary);

// result.json's "verdict" and "kkt" objects.
nlohmann::json verdict_json(const ConminProblem& problem, const ConminVerdict& v);
nlohmann::json verdict_json(const std::vector<std::string>& variable_names, const ConminVerdict& v);
// The text appended to report.txt after the legacy printout (and printed by --explain).
std::string verdict_text(const ConminProblem& problem, const ConminVerdict& v);

}  // namespace propopt
