// Ply stresses of the blade in its converged coupled state: the plate of one laminate
// under the aerodynamic section loads of the converged loop plus the centrifugal load of the blade
// rotating at operating.rpm, and the largest failure indices over every ply.
//
//   K u = f_aero + f_cf,   f_cf the consistent nodal forces (u DOF, spanwise) of the body force
//   rho h(x, y) omega^2 (r_hub + x) per unit plate area (Reddy's FSDT, linear: the two superpose);
//   at each 3x3 Gauss point of each element the generalised strains (eps0, kappa), at the bottom
//   and top face of each ply eps = eps0 + z kappa, eps_12 = T_eps(theta) eps, sigma_12 = Q eps_12
//   (fem/laminate.hpp, Reddy eqs. 2.3.10 and 2.4.7), and
//     Tsai-Wu  FI = F1 s1 + F2 s2 + F11 s1^2 + F22 s2^2 + F66 t12^2 + 2 F12 s1 s2,
//              F1 = 1/Xt - 1/Xc, F2 = 1/Yt - 1/Yc, F11 = 1/(Xt Xc), F22 = 1/(Yt Yc), F66 = 1/S12^2,
//              F12 = -1/2 sqrt(F11 F22)  (Tsai & Hahn 1980; reference/ASSUMPTIONS.md);
//     max stress FI = max(s1/Xt or -s1/Xc, s2/Yt or -s2/Yc, |t12|/S12).
// The transverse shear stresses are not part of either plane-stress criterion.
#pragma once

#include <span>

#include "propopt/coupling/blade_structure.hpp"

namespace propopt {

struct PlyFailure {
  double tsai_wu = 0.0;     // largest Tsai-Wu index
  double max_stress = 0.0;  // largest max-stress index
};

// Consistent nodal forces of the centrifugal body force (spanwise, u DOF) of the blade rotating at
// omega (rad/s) with the given density (kg/m^3).
Eigen::VectorXd centrifugal_nodal_loads(const BladeGeometry& geometry, double density, double omega);

// The failure indices of `blade` (its material must have strengths) under the section loads and
// the centrifugal load. Throws std::invalid_argument without strengths.
PlyFailure blade_ply_failure(const BladeStructure& blade, std::span<const SectionLoad> loads, double density,
                             double omega);
// The same with the centrifugal nodal load already built (it depends on the geometry, density and
// omega only, so one is built for all the laminates of an analysis).
PlyFailure blade_ply_failure(const BladeStructure& blade, std::span<const SectionLoad> loads,
                             const Eigen::VectorXd& centrifugal_load);

}  // namespace propopt
