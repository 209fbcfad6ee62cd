// FSDT element stiffness of the 9-node quadrilateral.
//
// Generalised strains (Reddy eq. 3.4.8): membrane eps0 = (u,x, v,y, u,y + v,x),
// curvature kappa = (phi_x,x, phi_y,y, phi_x,y + phi_y,x), shear gamma = (w,y + phi_y, w,x + phi_x).
// For node b the strain-displacement operator is sparse, so C B_b and B_a^T (C B_b) are formed
// row by row instead of as dense 8 x 45 products.
#include "element_matrix.hpp"

#include <array>
#include <stdexcept>

namespace fem {
namespace {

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

constexpr int kMaxPoints = 9;  // the 3 x 3 rule
// The operators of node b transposed, (C B_b)^T and (As B_s,b)^T, so that the sums below run down
// their contiguous columns (each entry is still the same product and sum of the same scalars).
using MembraneBendingOperator = Eigen::Matrix<double, 4, 6>;  // rows u, v, phi_x, phi_y of node b
using ShearOperator = Eigen::Matrix<double, 3, 2>;            // rows w, phi_x, phi_y; columns gamma_yz, gamma_xz

void check_point_count(std::size_t n) {
  if (n > kMaxPoints) throw std::logic_error("element_matrix: more than 9 Gauss points");
}

// S_b^T = (C B_b)^T (4 x 6) of every node b at one Gauss point.
void membrane_bending_operators(const GaussPointData& g, const UnitSectionStiffness& lam,
                                std::array<MembraneBendingOperator, 9>& S) {
  const Matrix6 C = membrane_bending_matrix(lam, g.h, g.weight_detJ);
  for (int b = 0; b < 9; ++b) {
    const double nx = g.dN_dx(b), ny = g.dN_dy(b);
    S[b].row(0) = (nx * C.col(0) + ny * C.col(2)).transpose();
    S[b].row(1) = (ny * C.col(1) + nx * C.col(2)).transpose();
    S[b].row(2) = (nx * C.col(3) + ny * C.col(5)).transpose();
    S[b].row(3) = (ny * C.col(4) + nx * C.col(5)).transpose();
  }
}

// Adds the membrane, coupling and bending part, summed over the Gauss points. Each entry of a
// block b >= a is B_a^T C B_b of the points added in their order into a sum kept beside K and then
// added to K, which holds zero there: every entry is the same ordered sum, with the same rounding,
// as adding each point into K (an earlier version did), without loading and storing K at each point.
void add_membrane_bending(const std::vector<GaussPointData>& points, const UnitSectionStiffness& lam, ElementMatrix& K) {
  check_point_count(points.size());
  std::array<std::array<MembraneBendingOperator, 9>, kMaxPoints> S;
  for (std::size_t p = 0; p < points.size(); ++p) membrane_bending_operators(points[p], lam, S[p]);
  for (int a = 0; a < 9; ++a)
    for (int b = a; b < 9; ++b) {
      Eigen::Matrix4d sum = Eigen::Matrix4d::Zero();  // transposed: sum(c, r) is the block's (r, c)
      for (std::size_t p = 0; p < points.size(); ++p) {
        const double nx = points[p].dN_dx(a), ny = points[p].dN_dy(a);
        const auto& Sb = S[p][b];
        sum.col(0) += nx * Sb.col(0) + ny * Sb.col(2);
        sum.col(1) += ny * Sb.col(1) + nx * Sb.col(2);
        sum.col(2) += nx * Sb.col(3) + ny * Sb.col(5);
        sum.col(3) += ny * Sb.col(4) + nx * Sb.col(5);
      }
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) K(5 * a + kMembraneBendingDof[r], 5 * b + kMembraneBendingDof[c]) += sum(c, r);
    }
}

// Adds the transverse shear part, summed over its Gauss points. The sums start from K's entries
// (the membrane-bending part on phi_x, phi_y) and add the points in their order, as adding each
// point into K does.
void add_transverse_shear(const std::vector<GaussPointData>& points, const UnitSectionStiffness& lam, ElementMatrix& K) {
  check_point_count(points.size());
  std::array<std::array<ShearOperator, 9>, kMaxPoints> S;
  for (std::size_t p = 0; p < points.size(); ++p) {
    const GaussPointData& g = points[p];
    const Eigen::Matrix2d As = (g.weight_detJ * g.h) * lam.As1;
    for (int b = 0; b < 9; ++b) {
      S[p][b].row(0) = (g.dN_dy(b) * As.col(0) + g.dN_dx(b) * As.col(1)).transpose();
      S[p][b].row(1) = (g.N(b) * As.col(1)).transpose();
      S[p][b].row(2) = (g.N(b) * As.col(0)).transpose();
    }
  }
  for (int a = 0; a < 9; ++a)
    for (int b = a; b < 9; ++b) {
      Eigen::Matrix3d sum;  // transposed: sum(c, r) is the block's (r, c)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) sum(c, r) = K(5 * a + kShearDof[r], 5 * b + kShearDof[c]);
      for (std::size_t p = 0; p < points.size(); ++p) {
        const GaussPointData& g = points[p];
        const auto& Sb = S[p][b];
        sum.col(0) += g.dN_dy(a) * Sb.col(0) + g.dN_dx(a) * Sb.col(1);
        sum.col(1) += g.N(a) * Sb.col(1);
        sum.col(2) += g.N(a) * Sb.col(0);
      }
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) K(5 * a + kShearDof[r], 5 * b + kShearDof[c]) = sum(c, r);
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
  add_membrane_bending(geometry.full, laminate, K);
  add_transverse_shear(rule == PlateSettings::ShearIntegration::selective ? geometry.reduced : geometry.full, laminate, K);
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
