// The verdict of a `propopt conmin` run: the first-order check (conmin/verdict.hpp) at the final
// point with the problem file's functions, the supplied gradients checked against central
// differences, and the stop reason said honestly ("stopped because ..." unless the check agrees
// that the point is an optimum). The extra evaluations are made after the run, outside CONMIN's
// call sequence, and are never recorded in trace.csv.
#pragma once

#include <conmin/conmin.hpp>
#include <conmin/verdict.hpp>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "conmin_problem.hpp"

namespace propopt {

struct ConminVerdict {
  conmin::Verdict verdict;                        // on the supplied gradients where given
  std::string gradients_used;                     // "supplied", "central differences", "mixed"
  std::vector<conmin::GradientMismatch> wrong_gradient;  // supplied vs central, worst first
  std::string stop;                               // "stopped because ..." / "converged: ..."
  std::string headline;                           // the one-line answer for the terminal
  bool checked = true;                            // false: a function was NaN/Inf near the point
};

// The derivatives at x: supplied expressions where the file has them, central differences
// otherwise (`central` receives the central differences of every function, for the comparison).
conmin::PointDerivatives derivatives_at(const ConminProblem& problem, const std::vector<double>& x,
                                        conmin::PointDerivatives* central = nullptr);

// The supplied part of derivatives_at's answer, as conmin::compare_gradients takes it: df when the
// objective has a gradient expression (else empty), each constraint's gradient where it has one.
struct SuppliedGradients {
  std::vector<double> df;
  std::vector<std::vector<double>> dg;
};
SuppliedGradients supplied_gradients(const ConminProblem& problem, const conmin::PointDerivatives& point);

// The check at the run's final point.
ConminVerdict conmin_verdict(const ConminProblem& problem, const conmin::Summary& summary,
                             const conmin::VerdictTolerances& tolerances = {});

// The stop reason in plain words: "stopped because the objective changed by less than DELFUN
// (relative) for ITRM = 3 iterations", or "converged: ..." when the verdict is a KKT point.
std::string stop_sentence(const conmin::Summary& summary, conmin::VerdictKind kind);

// result.json's "verdict" and "kkt" objects.
nlohmann::json verdict_json(const ConminProblem& problem, const ConminVerdict& v);
// The text appended to report.txt after the legacy printout (and printed by --explain).
std::string verdict_text(const ConminProblem& problem, const ConminVerdict& v);

}  // namespace propopt
