// Eigen's simplicial sparse Cholesky (AMD ordering) of the reduced stiffness: the alternative to
// the banded LAPACK solver, independent of the node numbering.
#include <Eigen/SparseCholesky>
#include <cmath>
#include <string>

#include "factorization.hpp"

namespace fem {
namespace {

class SparseCholesky final : public Factorization {
 public:
  explicit SparseCholesky(const Eigen::SparseMatrix<double>& K) {
    const int n = static_cast<int>(K.rows());
    const Eigen::VectorXd diagonal = K.diagonal();
    for (int i = 0; i < n; ++i)
      if (!(diagonal(i) > 0.0) || !std::isfinite(diagonal(i)))
        throw SingularStiffness("stiffness matrix has a non-positive or NaN diagonal at equation " +
                                std::to_string(i) + " (zero thickness or zero stiffness?)");
    for (int k = 0; k < K.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(K, k); it; ++it)
        if (!std::isfinite(it.value())) throw SingularStiffness("stiffness matrix contains NaN or infinity");
    llt_.compute(K);
    if (llt_.info() != Eigen::Success)
      throw SingularStiffness("stiffness matrix is not positive definite: a mechanism or missing support");
    // Row i of K sits at position indices(i) of the permuted factor P K P^T = L L^T.
    const auto& indices = llt_.permutationP().indices();
    const Eigen::SparseMatrix<double> L = llt_.matrixL();
    const Eigen::VectorXd l = L.diagonal();
    for (int i = 0; i < n; ++i) {
      const double li = l(indices(i));
      if (li * li < kPivotTolerance * diagonal(i))
        throw SingularStiffness("stiffness matrix is singular to working precision at equation " +
                                std::to_string(i) + ": a mechanism or missing support");
    }
  }

  void solve_in_place(Eigen::MatrixXd& rhs) const override { rhs = llt_.solve(rhs).eval(); }

 private:
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt_;
};

}  // namespace

std::unique_ptr<Factorization> factor_sparse(int n, const std::vector<Eigen::Triplet<double>>& lower) {
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(lower.begin(), lower.end());
  return factor_sparse(K);
}

std::unique_ptr<Factorization> factor_sparse(const Eigen::SparseMatrix<double>& lower) {
  return std::make_unique<SparseCholesky>(lower);
}

}  // namespace fem
