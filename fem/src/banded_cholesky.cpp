// LAPACK banded Cholesky (dpbtrf / dpbtrs) of the reduced stiffness, called through the Fortran
// interface directly (no LAPACKE): character arguments carry their hidden length at the end.
//
// Thread safety without a lock: fem links Debian's threaded OpenBLAS (libopenblas0-pthread, see
// fem/CMakeLists.txt), whose buffers are allocated under OpenBLAS's own locks, so that concurrent
// calls from several threads are safe. (The serial build, libopenblas0-serial, has no such
// locking and races: OpenMathLib/OpenBLAS #2126, a false "not positive definite".) OpenBLAS is
// limited to one thread per call, once, before the first factorization: the callers (sweeps,
// finite-difference gradients) are parallel already, and one thread per call runs the same
// kernels in the same order as the serial build, so the factors are bit-identical to it. Each call
// holds a BlasCallPermit (blas_buffers.hpp): OpenBLAS's work buffers are reserved before the first
// one, so that a failed allocation is std::bad_alloc instead of OpenBLAS's endless retry.
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <string>

#include "blas_buffers.hpp"
#include "factorization.hpp"

extern "C" {
void dpbtrf_(const char* uplo, const int* n, const int* kd, double* ab, const int* ldab, int* info,
             std::size_t uplo_len);
void dpbtrs_(const char* uplo, const int* n, const int* kd, const int* nrhs, const double* ab,
             const int* ldab, double* b, const int* ldb, int* info, std::size_t uplo_len);
}

namespace fem {
namespace {

// True when no entry is NaN or infinite. A double is NaN or infinite exactly when its exponent
// field is all ones; the field lies in the high 32 bits, so the test is one 32-bit mask and
// compare an entry, without a branch, and the scan of the band (about 180,000 entries at the
// default blade mesh) vectorises (a branch per entry was slower: docs/performance.md, "fem").
bool all_finite(const std::vector<double>& values) {
  constexpr std::uint32_t kExponent = 0x7ff00000u;
  std::uint32_t non_finite = 0;
  for (const double v : values) {
    const auto high = static_cast<std::uint32_t>(std::bit_cast<std::uint64_t>(v) >> 32);
    non_finite |= static_cast<std::uint32_t>((high & kExponent) == kExponent);
  }
  return non_finite == 0;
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
    if (!all_finite(K_.ab)) throw SingularStiffness("stiffness matrix contains NaN or infinity");
    const int ldab = K_.kd + 1;
    int info = 0;
    {
      const BlasCallPermit permit;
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
    const BlasCallPermit permit;
    dpbtrs_("L", &K_.n, &K_.kd, &nrhs, K_.ab.data(), &ldab, rhs.data(), &ldb, &info, 1);
    if (info != 0) throw std::logic_error("dpbtrs: invalid argument " + std::to_string(-info));
  }

 private:
  BandMatrix K_;  // overwritten by its Cholesky factor L; its storage returns to the pool after
};

}  // namespace

std::vector<double> BandStoragePool::take(std::size_t size) {
  std::vector<double> storage;
  {
    const std::lock_guard guard(mutex_);
    for (auto it = free_.begin(); it != free_.end(); ++it)
      if (it->capacity() >= size) {
        storage = std::move(*it);
        free_.erase(it);
        break;
      }
  }
  if (storage.capacity() < size) return std::vector<double>(size, 0.0);  // none free: a new one
  storage.resize(size);  // no allocation: the capacity suffices
  // All bits zero is +0.0 (IEEE 754); memset is several times faster than a loop of stores.
  std::memset(storage.data(), 0, size * sizeof(double));
  return storage;
}

void BandStoragePool::give_back(std::vector<double> storage) {
  const std::lock_guard guard(mutex_);
  free_.push_back(std::move(storage));
}

std::unique_ptr<Factorization> factor_banded(BandMatrix K) {
  return std::make_unique<BandedCholesky>(std::move(K));
}

}  // namespace fem
