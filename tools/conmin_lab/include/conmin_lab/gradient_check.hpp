// `propopt conmin --check-gradients[=all]`: the gradient expressions of a problem file against
// central differences of its functions, at the start point (or at every iterate), naming the
// worst entries. The evaluations are made outside CONMIN's call sequence (never in trace.csv).
#pragma once

#include <conmin/verdict.hpp>

#include <string>
#include <vector>

#include "conmin_lab/problem.hpp"

namespace propopt {

struct GradientCheckPoint {
  std::string where;  // "start point", "iteration 3"
  std::vector<double> x;
  std::vector<conmin::GradientMismatch> worst;  // entries beyond the tolerance, worst first
  double largest_error = 0;                     // over every supplied entry
};

struct GradientCheck {
  double tolerance = 0;
  std::vector<GradientCheckPoint> points;
  bool passed() const;
  std::string text(const ConminProblem& problem) const;  // the terminal/gradient-check.txt text
};

// Throws InputError when the file supplies no gradient expression at all (nothing to check).
GradientCheck check_gradients(const ConminProblem& problem, const std::vector<std::vector<double>>& points,
                              const std::vector<std::string>& names, double tolerance = conmin::VerdictTolerances{}.gradient);

}  // namespace propopt
