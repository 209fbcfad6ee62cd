// Static condensation of the element centre nodes (see interior_condensation.hpp for the algebra).
#include "interior_condensation.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "factorization.hpp"

namespace fem {
namespace {

using InteriorVector = Eigen::Matrix<double, kInteriorDofs, 1>;

// f_i of load case `col`: the element's centre-node entries of the full load vectors.
InteriorVector interior_loads(const CondensedInterior& el, const Eigen::MatrixXd& full_loads, Eigen::Index col) {
  InteriorVector fi;
  for (int k = 0; k < kInteriorDofs; ++k) fi(k) = full_loads(el.interior_dofs[static_cast<std::size_t>(k)], col);
  return fi;
}

}  // namespace

std::vector<bool> centre_dof_mask(const Mesh& mesh) {
  // Condensing a node element by element is exact only when no other element shares it.
  std::vector<int> uses(static_cast<std::size_t>(mesh.num_nodes()), 0);
  for (const auto& conn : mesh.elements)
    for (const int node : conn) ++uses[static_cast<std::size_t>(node)];
  std::vector<bool> centre(static_cast<std::size_t>(kDofPerNode * mesh.num_nodes()), false);
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    const int node = mesh.elements[e][kCentreNode];
    if (uses[static_cast<std::size_t>(node)] != 1)
      throw std::invalid_argument("solver banded_condensed: the centre node " + std::to_string(node) +
                                  " of element " + std::to_string(e) +
                                  " is shared with another element (it must belong to one element only)");
    for (int c = 0; c < kDofPerNode; ++c) centre[static_cast<std::size_t>(dof_index(node, c))] = true;
  }
  return centre;
}

CondensedInterior condense_interior(const Mesh& mesh, std::size_t e, const std::array<int, 45>& equations,
                                    ElementMatrix& Ke) {
  CondensedInterior out;
  const auto& conn = mesh.elements[e];
  for (int a = 0; a < kCentreNode; ++a)
    for (int c = 0; c < kDofPerNode; ++c)
      out.boundary_dofs[static_cast<std::size_t>(kDofPerNode * a + c)] = dof_index(conn[static_cast<std::size_t>(a)], c);
  std::copy_n(equations.begin(), kBoundaryDofs, out.boundary_equations.begin());
  for (int c = 0; c < kDofPerNode; ++c)
    out.interior_dofs[static_cast<std::size_t>(c)] = dof_index(conn[kCentreNode], c);

  const Eigen::Matrix<double, kInteriorDofs, kInteriorDofs> Kii = Ke.bottomRightCorner<kInteriorDofs, kInteriorDofs>();
  out.interior.compute(Kii);
  // The same test as the banded factorization's: a pivot L_jj^2 far below K_jj is a mechanism.
  bool definite = out.interior.info() == Eigen::Success;
  for (int j = 0; definite && j < kInteriorDofs; ++j) {
    const double l = out.interior.matrixL()(j, j);
    definite = Kii(j, j) > 0.0 && l * l >= kPivotTolerance * Kii(j, j);
  }
  if (!definite)
    throw SingularStiffness("the centre-node stiffness of element " + std::to_string(e) +
                            " is not positive definite (zero thickness or zero stiffness?)");
  // K_ii^-1 once (5 x 5), then K_ii^-1 K_ib as a fixed-size coefficient product (at this size
  // Eigen's triangular solve with 40 right-hand sides cost several times as much).
  const Eigen::Matrix<double, kInteriorDofs, kInteriorDofs> Kii_inv =
      out.interior.solve(Eigen::Matrix<double, kInteriorDofs, kInteriorDofs>::Identity());
  const Eigen::Matrix<double, kInteriorDofs, kBoundaryDofs> Kib = Ke.bottomLeftCorner<kInteriorDofs, kBoundaryDofs>();
  out.coupling = Kii_inv.lazyProduct(Kib);
  // K_c = K_bb - K_bi (K_ii^-1 K_ib) is symmetric: its lower triangle column by column, each
  // entry's five products summed before the one subtraction (a vectorised loop over the rows of
  // a contiguous copy of K_bi), then mirrored, since assembly reads the entries whose global row
  // is below the diagonal, not the local lower triangle (faster than five axpys over the whole
  // block: docs/performance.md, "fem").
  const Eigen::Matrix<double, kBoundaryDofs, kInteriorDofs> Kbi = Ke.topRightCorner<kBoundaryDofs, kInteriorDofs>();
  for (int q = 0; q < kBoundaryDofs; ++q) {
    double* column = Ke.data() + ElementMatrix::RowsAtCompileTime * q;
    double c[kInteriorDofs];
    for (int k = 0; k < kInteriorDofs; ++k) c[k] = out.coupling(k, q);
    const double* kbi = Kbi.data();
    for (int p = q; p < kBoundaryDofs; ++p) {
      double sum = kbi[p] * c[0];
      for (int k = 1; k < kInteriorDofs; ++k) sum += kbi[kBoundaryDofs * k + p] * c[k];
      column[p] -= sum;
    }
  }
  for (int q = 0; q < kBoundaryDofs; ++q)
    for (int p = q + 1; p < kBoundaryDofs; ++p) Ke(q, p) = Ke(p, q);
  return out;
}

void condense_loads(const std::vector<CondensedInterior>& elements, const Eigen::MatrixXd& full_loads,
                    Eigen::MatrixXd& reduced) {
  for (const CondensedInterior& el : elements) {
    for (Eigen::Index col = 0; col < full_loads.cols(); ++col) {
      const InteriorVector fi = interior_loads(el, full_loads, col);
      // (K_ii^-1 K_ib)^T f_i = K_bi K_ii^-1 f_i (K symmetric), one boundary DOF at a time.
      for (int p = 0; p < kBoundaryDofs; ++p) {
        const int q = el.boundary_equations[static_cast<std::size_t>(p)];
        if (q < 0) continue;
        double sum = el.coupling(0, p) * fi(0);
        for (int k = 1; k < kInteriorDofs; ++k) sum += el.coupling(k, p) * fi(k);
        reduced(q, col) -= sum;
      }
    }
  }
}

void recover_interiors(const std::vector<CondensedInterior>& elements, const Eigen::MatrixXd& full_loads,
                       Eigen::MatrixXd& u) {
  for (const CondensedInterior& el : elements) {
    for (Eigen::Index col = 0; col < u.cols(); ++col) {
      const InteriorVector fi = interior_loads(el, full_loads, col);
      InteriorVector coupled = InteriorVector::Zero();
      for (int p = 0; p < kBoundaryDofs; ++p) {
        const double ub = u(el.boundary_dofs[static_cast<std::size_t>(p)], col);
        for (int k = 0; k < kInteriorDofs; ++k) coupled(k) += el.coupling(k, p) * ub;
      }
      const InteriorVector ui = el.interior.solve(fi) - coupled;
      for (int k = 0; k < kInteriorDofs; ++k) u(el.interior_dofs[static_cast<std::size_t>(k)], col) = ui(k);
    }
  }
}

}  // namespace fem
