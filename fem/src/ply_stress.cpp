// Ply strains and stresses from the FSDT mid-surface strains, and the Tsai-Wu failure index.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fem/laminate.hpp"
#include "ply_matrices.hpp"

namespace fem {

Eigen::Matrix3d stress_to_material_axes(double angle_deg);  // laminate.cpp
Eigen::Matrix3d strain_to_material_axes(double angle_deg);  // laminate.cpp

double tsai_wu_index(const Strengths& s, const Eigen::Vector3d& stress_12, double interaction_f12) {
  // Tsai & Wu (1971) in plane stress; F12 from the dimensionless interaction f12 (Tsai & Hahn).
  const double F1 = 1.0 / s.Xt - 1.0 / s.Xc;
  const double F2 = 1.0 / s.Yt - 1.0 / s.Yc;
  const double F11 = 1.0 / (s.Xt * s.Xc);
  const double F22 = 1.0 / (s.Yt * s.Yc);
  const double F66 = 1.0 / (s.S12 * s.S12);
  const double F12 = interaction_f12 * std::sqrt(F11 * F22);
  const double s1 = stress_12(0), s2 = stress_12(1), t12 = stress_12(2);
  return F1 * s1 + F2 * s2 + F11 * s1 * s1 + F22 * s2 * s2 + F66 * t12 * t12 + 2.0 * F12 * s1 * s2;
}

double max_stress_index(const Strengths& s, const Eigen::Vector3d& stress_12) {
  const double s1 = stress_12(0), s2 = stress_12(1), t12 = stress_12(2);
  const double fibre = s1 >= 0.0 ? s1 / s.Xt : -s1 / s.Xc;
  const double transverse = s2 >= 0.0 ? s2 / s.Yt : -s2 / s.Yc;
  return std::max({fibre, transverse, std::abs(t12) / s.S12});
}

namespace {

PlyPointState state_in_ply(const Material& m, const PlyMatrices& matrices, const GeneralizedStrains& strains,
                           double z, int ply) {
  PlyPointState st;
  st.ply = ply;
  st.z = z;
  st.strain_xy = strains.membrane + z * strains.curvature;  // FSDT: eps = eps0 + z kappa
  st.strain_12 = matrices.strain_to_material * st.strain_xy;
  st.stress_12 = matrices.reduced * st.strain_12;
  st.stress_xy = matrices.rotated * st.strain_xy;
  st.shear_stress = matrices.rotated_shear * strains.shear;
  if (m.strengths) st.tsai_wu = tsai_wu_index(*m.strengths, st.stress_12);
  return st;
}

PlyMatrices matrices_of(const Material& m, double angle_deg) {
  return {strain_to_material_axes(angle_deg), reduced_stiffness(m), rotated_reduced_stiffness(m, angle_deg),
          rotated_shear_stiffness(m, angle_deg)};
}

}  // namespace

std::vector<PlyMatrices> ply_matrices(const Material& m, const Layup& layup) {
  std::vector<PlyMatrices> plies;
  plies.reserve(layup.angles_deg.size());
  for (const double angle : layup.angles_deg) plies.push_back(matrices_of(m, angle));
  return plies;
}

void ply_states(const Material& m, const std::vector<double>& fractions, const std::vector<PlyMatrices>& plies,
                double h, const GeneralizedStrains& strains, std::vector<PlyPointState>& out) {
  out.clear();
  double z0 = -0.5 * h;
  for (std::size_t k = 0; k < fractions.size(); ++k) {
    const double z1 = z0 + fractions[k] * h;
    out.push_back(state_in_ply(m, plies[k], strains, z0, static_cast<int>(k)));
    out.push_back(state_in_ply(m, plies[k], strains, z1, static_cast<int>(k)));
    z0 = z1;
  }
}

PlyPointState ply_state(const Material& m, const Layup& layup, double h,
                        const GeneralizedStrains& strains, double z) {
  if (!(h > 0.0)) throw std::invalid_argument("ply_state: thickness h must be > 0");
  if (z < -0.5 * h * (1.0 + 1e-12) || z > 0.5 * h * (1.0 + 1e-12))
    throw std::invalid_argument("ply_state: z must lie in [-h/2, h/2]");
  // Find the ply that contains z (a point on an interface belongs to the ply above it, the top
  // face to the top ply).
  const auto fractions = layup.fractions();
  int ply = static_cast<int>(fractions.size()) - 1;
  double z_top = -0.5 * h;
  for (std::size_t k = 0; k < fractions.size(); ++k) {
    z_top += fractions[k] * h;
    if (z < z_top) { ply = static_cast<int>(k); break; }
  }
  return state_in_ply(m, matrices_of(m, layup.angles_deg[static_cast<std::size_t>(ply)]), strains, z, ply);
}

std::vector<PlyPointState> ply_states(const Material& m, const Layup& layup, double h,
                                      const GeneralizedStrains& strains) {
  std::vector<PlyPointState> out;
  ply_states(m, layup.fractions(), ply_matrices(m, layup), h, strains, out);
  return out;
}

}  // namespace fem
