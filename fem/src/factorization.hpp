// Factorizations of the reduced (supported) stiffness K (internal header): LAPACK's banded
// Cholesky dpbtrf/dpbtrs, or Eigen's sparse simplicial Cholesky. Both are safe to call from
// several threads at once (no lock: see banded_cholesky.cpp for the LAPACK build this needs). Both detect a singular or
// indefinite K by the Cholesky pivots and throw fem::SingularStiffness.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <mutex>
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

// Band storage of the factorizations of one mesh, kept for reuse. A new laminate's K is assembled
// into the storage of a model that is gone, so building models one after another allocates (and
// page-faults on) a band matrix only when more models are alive at once than ever before: a fresh
// 69 MB band of the 76 x 16 mesh cost more in page faults than its factorization. Thread-safe
// (the mutex guards only the list of free buffers, never the arithmetic).
class BandStoragePool {
 public:
  // A buffer of `size` zeros (reused when one of at least that capacity is free).
  std::vector<double> take(std::size_t size);
  void give_back(std::vector<double> storage);

 private:
  std::mutex mutex_;
  std::vector<std::vector<double>> free_;
};

// Lower triangle of a symmetric band matrix in LAPACK's 'L' band storage:
// ab[(i - j) + j (kd + 1)] = K(i, j) for j <= i <= j + kd. Its storage comes from a pool and goes
// back to it when the matrix (or the factorization that owns it) is destroyed.
struct BandMatrix {
  int n = 0, kd = 0;
  std::vector<double> ab;
  std::shared_ptr<BandStoragePool> pool;
  BandMatrix(int n_, int kd_, std::shared_ptr<BandStoragePool> pool_)
      : n(n_), kd(kd_),
        ab(pool_->take(static_cast<std::size_t>(n_) * static_cast<std::size_t>(kd_ + 1))),
        pool(std::move(pool_)) {}
  BandMatrix(BandMatrix&&) noexcept = default;
  BandMatrix& operator=(BandMatrix&&) = delete;
  BandMatrix(const BandMatrix&) = delete;
  BandMatrix& operator=(const BandMatrix&) = delete;
  ~BandMatrix() {
    if (pool && !ab.empty()) pool->give_back(std::move(ab));
  }
  double& lower(int i, int j) { return ab[static_cast<std::size_t>(i - j) + static_cast<std::size_t>(j) * static_cast<std::size_t>(kd + 1)]; }
};

std::unique_ptr<Factorization> factor_banded(BandMatrix K);
std::unique_ptr<Factorization> factor_sparse(int n, const std::vector<Eigen::Triplet<double>>& lower);
// The same from the lower triangle already assembled (the modal analysis keeps it).
std::unique_ptr<Factorization> factor_sparse(const Eigen::SparseMatrix<double>& lower);

}  // namespace fem
