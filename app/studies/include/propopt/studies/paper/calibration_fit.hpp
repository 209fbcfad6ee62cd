// A small bounded least-squares fit (Levenberg-Marquardt with a forward-difference Jacobian) for
// the calibration of a few named physical settings. Deliberately plain: the problems have two or
// three unknowns and a handful of residuals.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

namespace propopt {

// Residuals r(p); may throw (an AnalysisError of the model ends the fit and is passed on).
using ResidualFunction = std::function<std::vector<double>(std::span<const double> parameters)>;

struct FitSettings {
  int max_iterations = 30;
  double tolerance = 1e-10;          // stop when the sum of squares changes by less (relative) or is below
  double step_relative = 1e-4;       // forward-difference step, relative to max(|p|, 1e-3)
  double initial_damping = 1e-3;     // Levenberg-Marquardt lambda (relative to diag(J^T J))
};

struct FitResult {
  std::vector<double> parameters;
  std::vector<double> residuals_initial, residuals;
  double sum_of_squares_initial = 0.0, sum_of_squares = 0.0;
  int iterations = 0, evaluations = 0;
  int failed_evaluations = 0;  // trial steps whose residuals were not numbers (a failed analysis): rejected
  bool converged = false;
  std::string message;
};

// Minimizes sum r_i(p)^2 with lower <= p <= upper (box by projection). Throws std::invalid_argument
// for inconsistent sizes or bounds.
FitResult fit_least_squares(const ResidualFunction& residuals, std::vector<double> start,
                            const std::vector<double>& lower, const std::vector<double>& upper,
                            const FitSettings& settings = {});

}  // namespace propopt
