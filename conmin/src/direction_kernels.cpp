// CNMN05's B = -A'A and CNMN08's pivot, restructured for the machine with bit-identical results
// (see direction_kernels.hpp). Why each arrangement keeps the bits:
// - B(k,l): the legacy code forms one chain of NDV+1 dependent subtractions per entry, in row
//   order. Here sixteen entries (a 4 x 4 block) advance together, two per SIMD register, each
//   lane still 0 - A(1,k)A(1,l) - A(2,k)A(2,l) - ... in row order with one rounding per
//   operation (no fused multiply-add: the library is built with -ffp-contract=off), so every
//   entry is the legacy value. A(r,k)A(r,l) = A(r,l)A(r,k) exactly, hence B(l,k) = B(k,l) and only
//   the upper triangle of blocks is computed.
// - The pivot: each B(r,j) changes by one operation, B(r,j) - B(r,p) B(p,j), from values that the
//   elimination does not modify (row p and the saved column p), so rows can be swept in any
//   order; sweeping down each column makes the inner loop contiguous.
#include "direction_kernels.hpp"

#include <algorithm>
#include <cstring>

namespace conmin::detail {

namespace {

#if defined(__GNUC__)
using Pair = double __attribute__((vector_size(16)));  // two lanes, two independent sums
#else
struct Pair {
  double lane[2];
  double operator[](int i) const { return lane[i]; }
  friend Pair operator*(Pair x, Pair y) { return {{x.lane[0] * y.lane[0], x.lane[1] * y.lane[1]}}; }
  friend Pair operator-(Pair x, Pair y) { return {{x.lane[0] - y.lane[0], x.lane[1] - y.lane[1]}}; }
};
#endif

Pair load_pair(const double* p) {
  Pair v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

Pair broadcast(double x) { return Pair{x, x}; }

constexpr std::size_t kBlock = 4;  // 4 x 4 entries of B at a time: 8 accumulator registers

}  // namespace

void negated_gram(const double* a, std::size_t lda, int rows, int cols, double* b, std::size_t ldb,
                  std::vector<double>& pack) {
  if (cols <= 0) return;
  const auto m = static_cast<std::size_t>(std::max(rows, 0));
  const auto n = static_cast<std::size_t>(cols);
  // Entries B(k,l), l >= k, with l in the trailing partial block (all of B when n < 4): one
  // chain per entry straight down the two columns of A.
  const std::size_t full = n / kBlock * kBlock;
  for (std::size_t l = full; l < n; ++l) {
    const double* al = a + l * lda;
    for (std::size_t k = 0; k <= l; ++k) {
      const double* ak = a + k * lda;
      double v = 0.;
      for (std::size_t r = 0; r < m; ++r) v = v - ak[r] * al[r];
      b[l * ldb + k] = v;
      b[k * ldb + l] = v;
    }
  }
  if (full == 0) return;
  // The full 4 x 4 blocks of the upper triangle of B(0..full-1, 0..full-1), from a row-major
  // copy of rows 1..NDV+1 of A (row r of the first `full` columns contiguous in `pack`).
  grow_to(pack, m * full);
  double* p = pack.data();
  for (std::size_t r = 0; r < m; ++r)
    for (std::size_t k = 0; k < full; ++k) p[r * full + k] = a[k * lda + r];
  for (std::size_t kb = 0; kb < full; kb += kBlock) {
    for (std::size_t lb = kb; lb < full; lb += kBlock) {
      // acc[i][h] holds B(kb+i, lb+2h) and B(kb+i, lb+2h+1), each its own chain over r.
      Pair acc[kBlock][2] = {};
      for (std::size_t r = 0; r < m; ++r) {
        const double* row = p + r * full;
        const Pair l01 = load_pair(row + lb);
        const Pair l23 = load_pair(row + lb + 2);
        for (std::size_t i = 0; i < kBlock; ++i) {
          const Pair ak = broadcast(row[kb + i]);
          acc[i][0] = acc[i][0] - ak * l01;
          acc[i][1] = acc[i][1] - ak * l23;
        }
      }
      for (std::size_t i = 0; i < kBlock; ++i) {
        const std::size_t k = kb + i;
        for (std::size_t jj = 0; jj < kBlock; ++jj) {
          const std::size_t l = lb + jj;
          const double v = acc[i][jj / 2][jj % 2];
          b[l * ldb + k] = v;
          b[k * ldb + l] = v;
        }
      }
    }
  }
}

void pivot(double* b, std::size_t ldb, int n, int p, double* c, double cbmax, double* multipliers) {
  const auto un = static_cast<std::size_t>(n);
  const auto up = static_cast<std::size_t>(p);
  double* colp = b + up * ldb;
  // [40] Row p times the reciprocal of the pivot (conmin/README.md, quirk 12.2).
  const double bb = 1. / colp[up];
  for (std::size_t j = 0; j < un; ++j) b[j * ldb + up] = bb * b[j * ldb + up];
  c[up] = cbmax;
  colp[up] = bb;
  // [60] Save the multipliers B(r,p) and clear column p below and above the pivot.
  double* __restrict mult = multipliers;
  for (std::size_t r = 0; r < un; ++r) mult[r] = colp[r];
  for (std::size_t r = 0; r < un; ++r)
    if (r != up) colp[r] = 0.;
  for (std::size_t r = 0; r < un; ++r)
    if (r != up) c[r] = c[r] - mult[r] * cbmax;
  // [50] B(r,j) = B(r,j) - B(r,p) B(p,j), column by column; below 8 rows without the vector
  // loops' set-up.
  if (un < 8) {
    for (std::size_t j = 0; j < un; ++j) {
      double* col = b + j * ldb;
      const double pj = col[up];
      for (std::size_t r = 0; r < un; ++r)
        if (r != up) col[r] = col[r] - mult[r] * pj;
    }
    return;
  }
  for (std::size_t j = 0; j < un; ++j) {
    double* __restrict col = b + j * ldb;
    const double pj = col[up];
    for (std::size_t r = 0; r < up; ++r) col[r] = col[r] - mult[r] * pj;
    for (std::size_t r = up + 1; r < un; ++r) col[r] = col[r] - mult[r] * pj;
  }
}

}  // namespace conmin::detail
