// FSDT element stiffness of the 9-node quadrilateral.
//
// Generalised strains (Reddy eq. 3.4.8): membrane eps0 = (u,x, v,y, u,y + v,x),
// curvature kappa = (phi_x,x, phi_y,y, phi_x,y + phi_y,x), shear gamma = (w,y + phi_y, w,x + phi_x).
// For node b the strain-displacement operator is sparse, so C B_b and B_a^T (C B_b) are formed
// row by row instead of as dense 8 x 45 products.
#include "element_matrix.hpp"

namespace fem {
namespace {

using Row4 = Eigen::Matrix<double, 1, 4>;
using Row3 = Eigen::Matrix<double, 1, 3>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
constexpr int kMembraneBendingDof[4] = {kU, kV, kPhiX, kPhiY};
constexpr int kShearDof[3] = {kW, kPhiX, kPhiY};

Matrix6 membrane_bending_matrix(const UnitSectionStiffness& lam, double h, double w) {
  Matrix6 C;
  C.topLeftCorner<3, 3>() = (w * h) * lam.A1;
  C.topRightCorner<3, 3>() = (w * h * h) * lam.B1;
  C.bottomLeftCorner<3, 3>() = (w * h * h) * lam.B1.transpose();
  C.bottomRightCorner<3, 3>() = (w * h * h * h) * lam.D1;
  return C;
}

// Adds the membrane, coupling and bending part at one Gauss point.
void add_membrane_bending(const GaussPointData& g, const UnitSectionStiffness& lam, ElementMatrix& K) {
  const Matrix6 C = membrane_bending_matrix(lam, g.h, g.weight_detJ);
  // S_b = C B_b (6 x 4, columns u, v, phi_x, phi_y of node b).
  Eigen::Matrix<double, 6, 4> S[9];
  for (int b = 0; b < 9; ++b) {
    const double nx = g.dN_dx(b), ny = g.dN_dy(b);
    S[b].col(0) = nx * C.col(0) + ny * C.col(2);
    S[b].col(1) = ny * C.col(1) + nx * C.col(2);
    S[b].col(2) = nx * C.col(3) + ny * C.col(5);
    S[b].col(3) = ny * C.col(4) + nx * C.col(5);
  }
  for (int a = 0; a < 9; ++a) {
    const double nx = g.dN_dx(a), ny = g.dN_dy(a);
    for (int b = a; b < 9; ++b) {
      const auto& Sb = S[b];
      const Row4 rows[4] = {nx * Sb.row(0) + ny * Sb.row(2), ny * Sb.row(1) + nx * Sb.row(2),
                            nx * Sb.row(3) + ny * Sb.row(5), ny * Sb.row(4) + nx * Sb.row(5)};
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) K(5 * a + kMembraneBendingDof[r], 5 * b + kMembraneBendingDof[c]) += rows[r](c);
    }
  }
}

// Adds the transverse shear part at one Gauss point.
void add_transverse_shear(const GaussPointData& g, const UnitSectionStiffness& lam, ElementMatrix& K) {
  const Eigen::Matrix2d As = (g.weight_detJ * g.h) * lam.As1;
  // S_b = As B_s,b (2 x 3, columns w, phi_x, phi_y of node b); row 0 = gamma_yz, row 1 = gamma_xz.
  Eigen::Matrix<double, 2, 3> S[9];
  for (int b = 0; b < 9; ++b) {
    S[b].col(0) = g.dN_dy(b) * As.col(0) + g.dN_dx(b) * As.col(1);
    S[b].col(1) = g.N(b) * As.col(1);
    S[b].col(2) = g.N(b) * As.col(0);
  }
  for (int a = 0; a < 9; ++a) {
    for (int b = a; b < 9; ++b) {
      const auto& Sb = S[b];
      const Row3 rows[3] = {g.dN_dy(a) * Sb.row(0) + g.dN_dx(a) * Sb.row(1), g.N(a) * Sb.row(1),
                            g.N(a) * Sb.row(0)};
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) K(5 * a + kShearDof[r], 5 * b + kShearDof[c]) += rows[r](c);
    }
  }
}

}  // namespace

UnitSectionStiffness element_laminate(const Material& m, const Layup& layup, const PlateSettings& s) {
  auto lam = unit_laminate_stiffness(m, layup, s.shear_correction);
  if (s.zero_bending_twisting_coupling) {
    lam.D1(0, 2) = lam.D1(2, 0) = 0.0;
    lam.D1(1, 2) = lam.D1(2, 1) = 0.0;
  }
  return lam;
}

void element_matrix(const ElementGeometry& geometry, const UnitSectionStiffness& laminate,
                    PlateSettings::ShearIntegration rule, ElementMatrix& K) {
  K.setZero();
  for (const auto& g : geometry.full) add_membrane_bending(g, laminate, K);
  const auto& shear_points =
      rule == PlateSettings::ShearIntegration::selective ? geometry.reduced : geometry.full;
  for (const auto& g : shear_points) add_transverse_shear(g, laminate, K);
  // Only the blocks b >= a were formed: mirror the upper triangle into the lower.
  for (int c = 0; c < 45; ++c)
    for (int r = c + 1; r < 45; ++r) K(r, c) = K(c, r);
}

void add_prestress_stiffness(const ElementGeometry& geometry,
                             const std::function<double(double x, double y)>& nx, ElementMatrix& K) {
  for (const auto& g : geometry.full) {
    const double scale = nx(g.x, g.y) * g.weight_detJ;
    for (int a = 0; a < 9; ++a)
      for (int b = 0; b < 9; ++b) K(5 * a + kW, 5 * b + kW) += scale * g.dN_dx(a) * g.dN_dx(b);
  }
}

}  // namespace fem
