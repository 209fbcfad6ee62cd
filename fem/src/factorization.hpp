// Factorizations of the reduced (supported) stiffness K (internal header): LAPACK's banded
// Cholesky dpbtrf/dpbtrs, or Eigen's sparse simplicial Cholesky. Both detect a singular or
// indefinite K by the Cholesky pivots and throw fem::SingularStiffness.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "fem/plate_model.hpp"

namespace fem {

// A pivot d_i = L_ii^2 below kPivotTolerance * K_ii means that column i is (numerically) a
// combination of the previous ones: a mechanism or a zero stiffness, not a stiff structure.
inline constexpr double kPivotTolerance = 1e-11;

class Factorization {
 public:
  virtual ~Factorization() = default;
  // Overwrites each column of rhs (reduced numbering) with K^-1 rhs.
  virtual void solve_in_place(Eigen::MatrixXd& rhs) const = 0;
};

// Lower triangle of a symmetric band matrix in LAPACK's 'L' band storage:
// ab[(i - j) + j (kd + 1)] = K(i, j) for j <= i <= j + kd.
struct BandMatrix {
  int n = 0, kd = 0;
  std::vector<double> ab;
  BandMatrix(int n_, int kd_) : n(n_), kd(kd_), ab(static_cast<std::size_t>(n_) * static_cast<std::size_t>(kd_ + 1), 0.0) {}
  double& lower(int i, int j) { return ab[static_cast<std::size_t>(i - j) + static_cast<std::size_t>(j) * static_cast<std::size_t>(kd + 1)]; }
};

std::unique_ptr<Factorization> factor_banded(BandMatrix K);
std::unique_ptr<Factorization> factor_sparse(int n, const std::vector<Eigen::Triplet<double>>& lower);

}  // namespace fem
