// LAPACK banded Cholesky (dpbtrf / dpbtrs) of the reduced stiffness, called through the Fortran
// interface directly (no LAPACKE): character arguments carry their hidden length at the end.
#include <cmath>
#include <cstddef>
#include <mutex>
#include <string>

#include "factorization.hpp"

extern "C" {
void dpbtrf_(const char* uplo, const int* n, const int* kd, double* ab, const int* ldab, int* info,
             std::size_t uplo_len);
void dpbtrs_(const char* uplo, const int* n, const int* kd, const int* nrhs, const double* ab,
             const int* ldab, double* b, const int* ldb, int* info, std::size_t uplo_len);
}

namespace fem {
namespace {

// The system LAPACK may be OpenBLAS built without locking (Debian's libopenblas0-serial), whose
// dpbtrf/dpbtrs race when two threads call them at once (OpenMathLib/OpenBLAS #2126: a false
// "not positive definite"). Every call into LAPACK therefore holds one process-wide lock, so that
// PlateModel stays safe to factor and solve from several threads.
std::mutex& lapack_lock() {
  static std::mutex lock;
  return lock;
}

class BandedCholesky final : public Factorization {
 public:
  explicit BandedCholesky(BandMatrix K) : K_(std::move(K)) {
    std::vector<double> diagonal(static_cast<std::size_t>(K_.n));
    for (int i = 0; i < K_.n; ++i) {
      diagonal[static_cast<std::size_t>(i)] = K_.lower(i, i);
      if (!(K_.lower(i, i) > 0.0))
        throw SingularStiffness("stiffness matrix has a non-positive or NaN diagonal at equation " +
                                std::to_string(i) + " (zero thickness or zero stiffness?)");
    }
    for (double v : K_.ab)
      if (!std::isfinite(v)) throw SingularStiffness("stiffness matrix contains NaN or infinity");
    const int ldab = K_.kd + 1;
    int info = 0;
    {
      const std::lock_guard guard(lapack_lock());
      dpbtrf_("L", &K_.n, &K_.kd, K_.ab.data(), &ldab, &info, 1);
    }
    if (info > 0)
      throw SingularStiffness("stiffness matrix is not positive definite (Cholesky pivot " +
                              std::to_string(info) + " <= 0): a mechanism or missing support");
    if (info < 0) throw std::logic_error("dpbtrf: invalid argument " + std::to_string(-info));
    for (int i = 0; i < K_.n; ++i) {
      const double l = K_.lower(i, i);
      if (l * l < kPivotTolerance * diagonal[static_cast<std::size_t>(i)])
        throw SingularStiffness("stiffness matrix is singular to working precision at equation " +
                                std::to_string(i) + ": a mechanism or missing support");
    }
  }

  void solve_in_place(Eigen::MatrixXd& rhs) const override {
    const int ldab = K_.kd + 1, nrhs = static_cast<int>(rhs.cols()), ldb = K_.n;
    int info = 0;
    {
      const std::lock_guard guard(lapack_lock());
      dpbtrs_("L", &K_.n, &K_.kd, &nrhs, K_.ab.data(), &ldab, rhs.data(), &ldb, &info, 1);
    }
    if (info != 0) throw std::logic_error("dpbtrs: invalid argument " + std::to_string(-info));
  }

 private:
  BandMatrix K_;  // overwritten by its Cholesky factor L
};

}  // namespace

std::unique_ptr<Factorization> factor_banded(BandMatrix K) {
  return std::make_unique<BandedCholesky>(std::move(K));
}

}  // namespace fem
