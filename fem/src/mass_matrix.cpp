// Consistent mass matrix of the FSDT 9-node element: translational and rotary inertia of the stack.
//
// With u = u0 + z phi_x, v = v0 + z phi_y, w = w0 (Reddy 2004 eq. 3.4.1) the kinetic energy of the
// plate is T = 1/2 int int rho (u'^2 + v'^2 + w'^2) dz dA
//            = 1/2 int [I0 (u0'^2 + v0'^2 + w0'^2) + 2 I1 (u0' phi_x' + v0' phi_y') + I2 (phi_x'^2 + phi_y'^2)] dA
// (Reddy eq. 3.4.12 for I0, I1, I2); the same shape functions as K give the consistent M.
#include "mass_matrix.hpp"
#include "propopt/common/number_text.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fem {

std::vector<double> PlyDensities::per_ply(const Layup& layup) const {
  if (kg_per_m3.size() == 1) return std::vector<double>(layup.angles_deg.size(), kg_per_m3.front());
  return kg_per_m3;
}

void PlyDensities::validate(const Layup& layup) const {
  if (kg_per_m3.empty()) throw std::invalid_argument("density: give one value (kg/m^3) or one a ply");
  if (kg_per_m3.size() != 1 && kg_per_m3.size() != layup.angles_deg.size())
    throw std::invalid_argument("density must have one value or one a ply (" +
                                std::to_string(layup.angles_deg.size()) + "), got " +
                                std::to_string(kg_per_m3.size()));
  for (std::size_t k = 0; k < kg_per_m3.size(); ++k)
    if (!(kg_per_m3[k] > 0.0) || !std::isfinite(kg_per_m3[k]))
      throw std::invalid_argument("density[" + std::to_string(k) + "] must be a finite number > 0 (kg/m^3), got " +
                                  propopt_common::shown_number(kg_per_m3[k]));
}

UnitInertia unit_inertia(const Layup& layup, const PlyDensities& density) {
  layup.validate();
  density.validate(layup);
  // Plies stacked from z = -1/2 (h = 1), as in unit_laminate_stiffness.
  const auto fractions = layup.fractions();
  const auto rho = density.per_ply(layup);
  UnitInertia I;
  double z0 = -0.5;
  for (std::size_t k = 0; k < fractions.size(); ++k) {
    const double z1 = z0 + fractions[k];
    I.I0_1 += rho[k] * (z1 - z0);
    I.I1_1 += rho[k] * (z1 * z1 - z0 * z0) / 2.0;
    I.I2_1 += rho[k] * (z1 * z1 * z1 - z0 * z0 * z0) / 3.0;
    z0 = z1;
  }
  return I;
}

void element_mass_matrix(const ElementGeometry& geometry, const UnitInertia& inertia, ElementMatrix& M) {
  M.setZero();
  for (const auto& g : geometry.full) {
    const double h = g.h;
    const double I0 = g.weight_detJ * h * inertia.I0_1;
    const double I1 = g.weight_detJ * h * h * inertia.I1_1;
    const double I2 = g.weight_detJ * h * h * h * inertia.I2_1;
    for (int a = 0; a < 9; ++a)
      for (int b = 0; b < 9; ++b) {
        const double nn = g.N(a) * g.N(b);
        const int ra = 5 * a, cb = 5 * b;
        M(ra + kU, cb + kU) += nn * I0;
        M(ra + kV, cb + kV) += nn * I0;
        M(ra + kW, cb + kW) += nn * I0;
        M(ra + kPhiX, cb + kPhiX) += nn * I2;
        M(ra + kPhiY, cb + kPhiY) += nn * I2;
        M(ra + kU, cb + kPhiX) += nn * I1;
        M(ra + kPhiX, cb + kU) += nn * I1;
        M(ra + kV, cb + kPhiY) += nn * I1;
        M(ra + kPhiY, cb + kV) += nn * I1;
      }
  }
}

Eigen::MatrixXd element_mass(const Mesh& mesh, int element, const Layup& layup, const PlyDensities& density) {
  const MeshGeometry geometry(mesh);
  if (element < 0 || element >= static_cast<int>(mesh.elements.size()))
    throw std::invalid_argument("element index out of range");
  ElementMatrix M;
  element_mass_matrix(geometry.elements[static_cast<std::size_t>(element)], unit_inertia(layup, density), M);
  return M;
}

Eigen::MatrixXd assembled_mass(const Mesh& mesh, const Layup& layup, const PlyDensities& density) {
  const MeshGeometry geometry(mesh);
  const auto inertia = unit_inertia(layup, density);
  const Eigen::Index n = kDofPerNode * mesh.num_nodes();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  ElementMatrix Me;
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    element_mass_matrix(geometry.elements[e], inertia, Me);
    const auto& conn = mesh.elements[e];
    for (int a = 0; a < 9; ++a)
      for (int b = 0; b < 9; ++b)
        M.block<5, 5>(dof_index(conn[static_cast<std::size_t>(a)], 0), dof_index(conn[static_cast<std::size_t>(b)], 0)) +=
            Me.block<5, 5>(5 * a, 5 * b);
  }
  return M;
}

}  // namespace fem
