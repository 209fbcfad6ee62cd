// Static condensation of the element-internal (centre) node of each 9-node element (internal
// header; PlateSettings::Solver::banded_condensed).
//
// The centre node of a 9-node quadrilateral belongs to that element alone, so its five DOF can be
// eliminated element by element before assembly. With the element DOF split into the 40 boundary
// DOF b (corner and mid-side nodes) and the 5 interior DOF i,
//   [K_bb K_bi] [u_b]   [f_b]
//   [K_ib K_ii] [u_i] = [f_i],   u_i = K_ii^-1 (f_i - K_ib u_b),
// the assembled system keeps only u_b, with the condensed element stiffness and load
//   K_c = K_bb - K_bi K_ii^-1 K_ib,   f_c = f_b - K_bi K_ii^-1 f_i.
// This is the same linear system, exactly eliminated (no approximation): the solution differs
// from the uncondensed one by round-off only. It removes 380 of the 1,710 equations of the
// default 19 x 4 blade and narrows the band (the middle node line of each element row keeps 5 of
// its 9 nodes), so the banded Cholesky has less to do. The banded factorization's singularity
// test (a pivot L_jj^2 below 1e-11 K_jj) then compares with the condensed diagonal, which is at
// most the uncondensed one: exact mechanisms and zero thicknesses are caught as before, a
// near-mechanism at the threshold may pass here and not there.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "element_matrix.hpp"
#include "fem/mesh.hpp"

namespace fem {

inline constexpr int kCentreNode = 8;                                 // local node (mesh.hpp)
inline constexpr int kBoundaryDofs = kDofPerNode * kCentreNode;       // 40: nodes 0..7
inline constexpr int kInteriorDofs = kDofPerNode;                     // 5: node 8

// What the solve needs of one condensed element: where its DOF are and K_ii^-1 K_ib.
struct CondensedInterior {
  std::array<int, kBoundaryDofs> boundary_dofs{};  // full-vector DOF of nodes 0..7
  std::array<int, kBoundaryDofs> boundary_equations{};  // their equations (-1: constrained)
  std::array<int, kInteriorDofs> interior_dofs{};  // full-vector DOF of the centre node
  Eigen::Matrix<double, kInteriorDofs, kBoundaryDofs> coupling;  // K_ii^-1 K_ib
  Eigen::LLT<Eigen::Matrix<double, kInteriorDofs, kInteriorDofs>> interior;  // K_ii = L L^T
};

// true for the five DOF of every element's centre node (full-vector numbering).
std::vector<bool> centre_dof_mask(const Mesh& mesh);

// Condenses element e's matrix in place: afterwards Ke's top-left 40 x 40 block is K_c (the rest
// is left as it was). `equations` are the element's 45 equation numbers (-1 where none).
// Throws fem::SingularStiffness when K_ii is not positive definite.
CondensedInterior condense_interior(const Mesh& mesh, std::size_t e, const std::array<int, 45>& equations,
                                    ElementMatrix& Ke);

// reduced(eq(b), :) -= (K_ii^-1 K_ib)^T f_i for every element: the condensed loads f_c (reduced
// holds f_b in the equation numbering).
void condense_loads(const std::vector<CondensedInterior>& elements, const Eigen::MatrixXd& full_loads,
                    Eigen::MatrixXd& reduced);

// u(i, :) = K_ii^-1 f_i - K_ii^-1 K_ib u(b, :) for every element, once u holds the boundary DOF.
void recover_interiors(const std::vector<CondensedInterior>& elements, const Eigen::MatrixXd& full_loads,
                       Eigen::MatrixXd& u);

}  // namespace fem
