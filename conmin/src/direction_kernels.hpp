// The two inner loops of the direction subproblem, arranged for the machine while every result
// stays bit-identical to the legacy loop order: CNMN05's B = -A'A (DO 120) and one CNMN08 pivot
// (DO 40/50/60). Each entry is still the legacy ordered sum, one rounding per operation in the
// legacy order; only the order in which independent entries are computed changes. Internal
// header of the conmin library.
#pragma once

#include <cstddef>
#include <vector>

namespace conmin::detail {

/// Scratch that is written before it is read: grown to at least `size` entries, never shrunk, so
/// that no call allocates once the largest subproblem has been seen (the vector's own growth is
/// geometric).
inline void grow_to(std::vector<double>& scratch, std::size_t size) {
  if (scratch.size() < size) scratch.resize(size);
}

/// CNMN05 [120]: B(k,l) = 0 - A(1,k)A(1,l) - A(2,k)A(2,l) - ... - A(rows,k)A(rows,l) for
/// k, l < cols, A column-major with leading dimension lda, B column-major with leading dimension
/// ldb. Computes the upper triangle only (the product is commutative, so B is symmetric bit for
/// bit): 4 x 4 blocks of independent sums over a row-major copy of A kept in `pack` (grown when
/// needed, never shrunk: no allocation once the largest subproblem has been seen), and the
/// entries of a trailing partial block one chain at a time.
void negated_gram(const double* a, std::size_t lda, int rows, int cols, double* b, std::size_t ldb,
                  std::vector<double>& pack);

/// CNMN08 [40-60]: the pivot on B(p,p) of the n x n system B u = c (B column-major, leading
/// dimension ldb): row p times 1/B(p,p), c_p = cbmax, B(p,p) = 1/B(p,p), then every other row r
/// loses B(r,p) times row p (B(r,p) set to 0 first) and c_r loses B(r,p) cbmax. Eliminates
/// column by column (contiguous) with the multipliers B(r,p) saved in `multipliers` (size >= n).
void pivot(double* b, std::size_t ldb, int n, int p, double* c, double cbmax, double* multipliers);

}  // namespace conmin::detail
