// Ply and laminate stiffness of FSDT (Reddy 2004, Ch. 2-3).
#include "fem/laminate.hpp"
#include "propopt/common/number_text.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace fem {
namespace {

void require_positive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("material.") + name + " must be a finite number > 0, got " +
                                propopt_common::shown_number(value));
}

}  // namespace

void Strengths::validate() const {
  require_positive(Xt, "Xt");
  require_positive(Xc, "Xc");
  require_positive(Yt, "Yt");
  require_positive(Yc, "Yc");
  require_positive(S12, "S12");
}

Material Material::isotropic(double E, double nu) {
  const double G = E / (2.0 * (1.0 + nu));
  return Material{E, E, G, G, G, nu, std::nullopt};
}

void Material::validate() const {
  require_positive(E11, "E11");
  require_positive(E22, "E22");
  require_positive(G12, "G12");
  require_positive(G13, "G13");
  require_positive(G23, "G23");
  // Positive definiteness of the plane-stress compliance: 1 - nu12 nu21 > 0, nu21 = nu12 E22/E11.
  if (!std::isfinite(nu12) || !(nu12 * nu12 * E22 / E11 < 1.0))
    throw std::invalid_argument("material.nu12 must satisfy nu12^2 E22/E11 < 1, got nu12 = " +
                                propopt_common::shown_number(nu12));
  if (strengths) strengths->validate();
}

std::vector<double> Layup::fractions() const {
  if (!thickness_fractions.empty()) return thickness_fractions;
  const auto n = angles_deg.size();
  return std::vector<double>(n, n == 0 ? 0.0 : 1.0 / static_cast<double>(n));
}

void Layup::validate() const {
  if (angles_deg.empty()) throw std::invalid_argument("layup must list at least one ply angle");
  for (std::size_t k = 0; k < angles_deg.size(); ++k)
    if (!std::isfinite(angles_deg[k]))
      throw std::invalid_argument("layup[" + std::to_string(k) + "] must be a finite angle in degrees");
  if (thickness_fractions.empty()) return;
  if (thickness_fractions.size() != angles_deg.size())
    throw std::invalid_argument("layup thickness_fractions must have one entry per ply (" +
                                std::to_string(angles_deg.size()) + ")");
  double sum = 0.0;
  for (std::size_t k = 0; k < thickness_fractions.size(); ++k) {
    if (!(thickness_fractions[k] > 0.0))
      throw std::invalid_argument("layup thickness_fractions[" + std::to_string(k) + "] must be > 0");
    sum += thickness_fractions[k];
  }
  if (std::abs(sum - 1.0) > 1e-9)
    throw std::invalid_argument("layup thickness_fractions must sum to 1, got " + propopt_common::shown_number(sum));
}

Eigen::Matrix3d reduced_stiffness(const Material& m) {
  // Reddy eq. (2.4.7): Q11 = E1/(1 - nu12 nu21), Q12 = nu12 E2/(1 - nu12 nu21), Q66 = G12.
  const double nu21 = m.nu12 * m.E22 / m.E11;
  const double denom = 1.0 - m.nu12 * nu21;
  Eigen::Matrix3d Q = Eigen::Matrix3d::Zero();
  Q(0, 0) = m.E11 / denom;
  Q(0, 1) = Q(1, 0) = m.nu12 * m.E22 / denom;
  Q(1, 1) = m.E22 / denom;
  Q(2, 2) = m.G12;
  return Q;
}

Eigen::Matrix3d stress_to_material_axes(double angle_deg);
Eigen::Matrix3d strain_to_material_axes(double angle_deg);

// sigma_12 = T sigma_xy for a ply whose fibre is at +theta from x (rotation about +z).
Eigen::Matrix3d stress_to_material_axes(double angle_deg) {
  const double t = angle_deg * std::numbers::pi / 180.0;
  const double c = std::cos(t), s = std::sin(t);
  Eigen::Matrix3d T;
  T << c * c, s * s, 2.0 * s * c,
       s * s, c * c, -2.0 * s * c,
       -s * c, s * c, c * c - s * s;
  return T;
}

// eps_12 = Te eps_xy with engineering shear strains.
Eigen::Matrix3d strain_to_material_axes(double angle_deg) {
  const double t = angle_deg * std::numbers::pi / 180.0;
  const double c = std::cos(t), s = std::sin(t);
  Eigen::Matrix3d Te;
  Te << c * c, s * s, s * c,
        s * s, c * c, -s * c,
        -2.0 * s * c, 2.0 * s * c, c * c - s * s;
  return Te;
}

Eigen::Matrix3d rotated_reduced_stiffness(const Material& m, double angle_deg) {
  // sigma_xy = T^-1 Q Te eps_xy; T^-1 = Te^T for these two transformation matrices.
  const Eigen::Matrix3d Te = strain_to_material_axes(angle_deg);
  const Eigen::Matrix3d Qbar = Te.transpose() * reduced_stiffness(m) * Te;
  return 0.5 * (Qbar + Qbar.transpose());
}

Eigen::Matrix2d rotated_shear_stiffness(const Material& m, double angle_deg) {
  // gamma_13 = c gamma_xz + s gamma_yz, gamma_23 = -s gamma_xz + c gamma_yz (Reddy eq. 2.4.10).
  const double t = angle_deg * std::numbers::pi / 180.0;
  const double c = std::cos(t), s = std::sin(t);
  Eigen::Matrix2d Qs;  // order (yz, xz)
  Qs(0, 0) = m.G23 * c * c + m.G13 * s * s;  // Q44
  Qs(1, 1) = m.G13 * c * c + m.G23 * s * s;  // Q55
  Qs(0, 1) = Qs(1, 0) = (m.G13 - m.G23) * c * s;  // Q45
  return Qs;
}

UnitSectionStiffness unit_laminate_stiffness(const Material& m, const Layup& layup,
                                             double shear_correction) {
  // Reddy eq. (3.3.17): A = sum Qbar (z_k+1 - z_k), B = 1/2 sum Qbar (z_k+1^2 - z_k^2),
  // D = 1/3 sum Qbar (z_k+1^3 - z_k^3), As = K sum Qs (z_k+1 - z_k), here with h = 1.
  UnitSectionStiffness u{Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(),
                         Eigen::Matrix2d::Zero()};
  const auto fractions = layup.fractions();
  double z0 = -0.5;
  for (std::size_t k = 0; k < layup.angles_deg.size(); ++k) {
    const double z1 = z0 + fractions[k];
    const Eigen::Matrix3d Qbar = rotated_reduced_stiffness(m, layup.angles_deg[k]);
    u.A1 += Qbar * (z1 - z0);
    u.B1 += Qbar * (z1 * z1 - z0 * z0) / 2.0;
    u.D1 += Qbar * (z1 * z1 * z1 - z0 * z0 * z0) / 3.0;
    u.As1 += shear_correction * rotated_shear_stiffness(m, layup.angles_deg[k]) * (z1 - z0);
    z0 = z1;
  }
  return u;
}

SectionStiffness UnitSectionStiffness::at_thickness(double h) const {
  return SectionStiffness{h * A1, h * h * B1, h * h * h * D1, h * As1};
}

SectionStiffness laminate_stiffness(const Material& m, const Layup& layup, double h,
                                    double shear_correction) {
  if (!(h > 0.0)) throw std::invalid_argument("laminate thickness h must be > 0");
  return unit_laminate_stiffness(m, layup, shear_correction).at_thickness(h);
}

}  // namespace fem
