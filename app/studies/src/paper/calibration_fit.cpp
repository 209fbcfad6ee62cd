#include "propopt/studies/paper/calibration_fit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace propopt {
namespace {

double sum_of_squares(const std::vector<double>& r) {
  double s = 0.0;
  for (double v : r) s += v * v;
  return s;
}

Eigen::VectorXd as_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

void project(std::vector<double>& p, const std::vector<double>& lower, const std::vector<double>& upper) {
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = std::clamp(p[i], lower[i], upper[i]);
}

// Forward-difference Jacobian; the step goes backwards at an upper bound.
Eigen::MatrixXd jacobian(const ResidualFunction& residuals, const std::vector<double>& p, const std::vector<double>& r0,
                         const std::vector<double>& upper, double step_relative, int& evaluations) {
  Eigen::MatrixXd J(static_cast<Eigen::Index>(r0.size()), static_cast<Eigen::Index>(p.size()));
  for (std::size_t k = 0; k < p.size(); ++k) {
    std::vector<double> q = p;
    double h = step_relative * std::max(std::abs(p[k]), 1e-3);
    if (q[k] + h > upper[k]) h = -h;
    q[k] += h;
    const auto r = residuals(q);
    ++evaluations;
    for (std::size_t i = 0; i < r0.size(); ++i)
      J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = (r[i] - r0[i]) / h;
  }
  return J;
}

}  // namespace

FitResult fit_least_squares(const ResidualFunction& residuals, std::vector<double> start,
                            const std::vector<double>& lower, const std::vector<double>& upper,
                            const FitSettings& settings) {
  if (start.empty() || lower.size() != start.size() || upper.size() != start.size())
    throw std::invalid_argument("calibration: start, lower and upper must have the same non-zero size");
  for (std::size_t i = 0; i < start.size(); ++i)
    if (!(lower[i] < upper[i])) throw std::invalid_argument("calibration: lower bound must be below upper bound");
  FitResult fit;
  project(start, lower, upper);
  fit.parameters = start;
  fit.residuals = residuals(start);
  fit.evaluations = 1;
  if (fit.residuals.empty()) throw std::invalid_argument("calibration: no residuals");
  fit.residuals_initial = fit.residuals;
  fit.sum_of_squares = fit.sum_of_squares_initial = sum_of_squares(fit.residuals);
  double lambda = settings.initial_damping;
  for (fit.iterations = 0; fit.iterations < settings.max_iterations; ++fit.iterations) {
    if (fit.sum_of_squares < settings.tolerance) {
      fit.converged = true;
      break;
    }
    const Eigen::MatrixXd J = jacobian(residuals, fit.parameters, fit.residuals, upper, settings.step_relative,
                                       fit.evaluations);
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * as_vector(fit.residuals);
    bool improved = false;
    // Levenberg-Marquardt: (J^T J + lambda diag(J^T J)) dp = -J^T r; raise lambda until the step helps.
    for (int attempt = 0; attempt < 12 && !improved; ++attempt) {
      Eigen::MatrixXd A = JtJ;
      A.diagonal() += lambda * JtJ.diagonal().cwiseMax(1e-12);
      const Eigen::VectorXd dp = A.ldlt().solve(-g);
      std::vector<double> trial = fit.parameters;
      for (std::size_t k = 0; k < trial.size(); ++k) trial[k] += dp(static_cast<Eigen::Index>(k));
      project(trial, lower, upper);
      const auto r = residuals(trial);
      ++fit.evaluations;
      const double s = sum_of_squares(r);
      if (!std::isfinite(s)) ++fit.failed_evaluations;  // a trial whose analysis failed: rejected, counted
      if (std::isfinite(s) && s < fit.sum_of_squares) {
        const double previous = fit.sum_of_squares;
        fit.parameters = trial;
        fit.residuals = r;
        fit.sum_of_squares = s;
        lambda = std::max(lambda / 10.0, 1e-12);
        improved = true;
        if (previous - s <= settings.tolerance * previous) fit.converged = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) {
      fit.converged = true;  // no descent step left: a (possibly bound-constrained) minimum
      fit.message = "no further decrease (minimum or bound reached)";
      break;
    }
    if (fit.converged) break;
  }
  if (fit.message.empty())
    fit.message = fit.converged ? "converged" : "iteration limit reached";
  return fit;
}

}  // namespace propopt
