// Stiffness of one FSDT 9-node element from its Gauss-point data (internal header).
#pragma once

#include <Eigen/Core>
#include <functional>

#include "fem/laminate.hpp"
#include "fem/plate_model.hpp"
#include "mesh_geometry.hpp"

namespace fem {

using ElementMatrix = Eigen::Matrix<double, 45, 45>;  // local DOF 5 a + component

// The laminate as the element uses it: thickness-normalised matrices, with the settings applied
// (D16 = D26 = 0 for the mechanism study).
UnitSectionStiffness element_laminate(const Material& m, const Layup& layup, const PlateSettings& s);

// K_e = sum_g w_g detJ [B_m; B_b]^T [A B; B D] [B_m; B_b] (3x3) + sum_g w_g detJ B_s^T As B_s
// (2x2 selective, or 3x3 full), with A = h A1, B = h^2 B1, D = h^3 D1, As = h As1 at each point.
void element_matrix(const ElementGeometry& geometry, const UnitSectionStiffness& laminate,
                    PlateSettings::ShearIntegration rule, ElementMatrix& K);

// Adds the geometric stiffness of an in-plane prestress N_x: sum_g w_g detJ N_x N_a,x N_b,x on w.
void add_prestress_stiffness(const ElementGeometry& geometry,
                             const std::function<double(double x, double y)>& nx, ElementMatrix& K);

}  // namespace fem
