// The fixed-point loop of the paper's Fig. 2, written for any map x -> G(x) of a vector (the
// elastic twist per blade element): x_{k+1} = x_k + omega_k (G(x_k) - x_k).
//   omega_k = relaxation (constant under-relaxation), or, with Aitken's delta-squared acceleration
//   (Irons & Tuck; Kuettler & Wall 2008, eq. 44):
//     omega_k = -omega_{k-1} r_{k-1}.(r_k - r_{k-1}) / |r_k - r_{k-1}|^2,   r_k = G(x_k) - x_k.
// Converged when max |G(x_k) - x_k| < tolerance. For a linear map G(x) = A x + b the plain loop
// grows without bound when A has a real eigenvalue above 1: that is static aeroelastic divergence.
// It is detected two ways, either of which ends the loop with FixedPointDivergence:
//   - the residual grows in the same direction for `growth_passes` passes in a row (with Aitken, a
//     negative factor, omega = 1/(1 - a) < 0 for a scalar gain a > 1, falls back to the plain
//     relaxed step, so a gain above 1 shows up as growth);
//   - |x| exceeds `divergence_limit` (a twist no linear plate model can carry).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <stdexcept>
#include <string>

namespace propopt {

struct FixedPointSettings {
  double tolerance = 1e-6;          // on max |G(x) - x|, in the units of x
  int max_passes = 60;              // evaluations of G
  double relaxation = 1.0;          // omega (first pass with Aitken), 0 < omega <= 1.5
  bool aitken = true;
  double divergence_limit = 1e300;  // |x|_inf above this is divergence
  int growth_passes = 4;            // consecutive growing, same-direction residuals = divergence
  void validate() const;            // throws std::invalid_argument naming the field
};

struct FixedPointResult {
  Eigen::VectorXd x;        // converged value (G(x) ~ x)
  int passes = 0;           // evaluations of G
  double last_change = 0;   // max |G(x) - x| at the last pass
  double gain = 0;          // |r_k| / |r_{k-1}| at the last pass (0 when unknown)
};

// Numerical trouble of the loop. Divergence is the physical instability (the twist grows without
// bound); NonConvergence is the iteration limit reached without it; NotFinite a NaN/inf from G.
struct FixedPointError : std::runtime_error {
  using std::runtime_error::runtime_error;
  int passes = 0;
};
struct FixedPointDivergence : FixedPointError { using FixedPointError::FixedPointError; };
struct FixedPointNonConvergence : FixedPointError { using FixedPointError::FixedPointError; };
struct FixedPointNotFinite : FixedPointError { using FixedPointError::FixedPointError; };

using FixedPointMap = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

// Throws one of the FixedPointError types (message says which test fired and at which pass).
FixedPointResult solve_fixed_point(const FixedPointMap& G, Eigen::VectorXd x0, const FixedPointSettings& s);

}  // namespace propopt
