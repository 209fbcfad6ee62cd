// Laminate mechanics of first-order shear deformation theory (FSDT, Reddy 2004 Ch. 3):
// ply reduced stiffness, its rotation to the plate axes, the A, B, D and transverse shear
// stiffness of a stack, ply strains and stresses, and the Tsai-Wu failure index.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace fem {

// Ply strengths for the Tsai-Wu criterion (Pa, all positive: Xc and Yc are magnitudes).
struct Strengths {
  double Xt, Xc, Yt, Yc, S12;
  void validate() const;  // throws std::invalid_argument naming the field
};

// Orthotropic ply in its material axes (1 = fibre, 2 = transverse in-plane, 3 = normal). Pa.
struct Material {
  double E11, E22, G12, G13, G23, nu12;
  std::optional<Strengths> strengths;  // needed only for failure indices
  // A one-layer isotropic material: E11 = E22 = E, G12 = G13 = G23 = E / (2 (1 + nu)), nu12 = nu.
  static Material isotropic(double E, double nu);
  void validate() const;  // moduli > 0, -1 < nu12, nu12^2 E22/E11 < 1; throws std::invalid_argument
};

// Stacking sequence, bottom ply (z = -h/2) first. Angles in degrees from the plate's +x axis
// toward +y (a rotation about +z).
struct Layup {
  std::vector<double> angles_deg;
  std::vector<double> thickness_fractions;  // empty = equal plies; else one per ply, summing to 1
  static Layup single_layer() { return Layup{{0.0}, {}}; }
  std::vector<double> fractions() const;  // the fractions actually used (equal if none given)
  void validate() const;                  // throws std::invalid_argument naming the field
};

// Stress resultants of the section: [N; M] = [A B; B D] [eps0; kappa], Q = As gamma with
// strain order (eps_xx, eps_yy, gamma_xy), shear order (gamma_yz, gamma_xz).
struct SectionStiffness {
  Eigen::Matrix3d A, B, D;
  Eigen::Matrix2d As;  // [A44 A45; A45 A55], shear correction included
};

// Plane-stress reduced stiffness Q of the ply in material axes (Reddy eq. 2.4.7).
Eigen::Matrix3d reduced_stiffness(const Material& m);
// Q-bar: the reduced stiffness in plate axes for a ply at angle theta (Reddy eq. 2.4.9).
Eigen::Matrix3d rotated_reduced_stiffness(const Material& m, double angle_deg);
// Transverse shear stiffness [Q44 Q45; Q45 Q55] in plate axes (Q44 = G23, Q55 = G13 at 0 deg).
Eigen::Matrix2d rotated_shear_stiffness(const Material& m, double angle_deg);

SectionStiffness laminate_stiffness(const Material& m, const Layup& layup, double h,
                                    double shear_correction = 5.0 / 6.0);

// Thickness-normalised stiffness: for a stack whose ply fractions do not change with h,
// A = h A1, B = h^2 B1, D = h^3 D1, As = h As1. Computed once per laminate, scaled per point.
struct UnitSectionStiffness {
  Eigen::Matrix3d A1, B1, D1;
  Eigen::Matrix2d As1;
  SectionStiffness at_thickness(double h) const;
};
UnitSectionStiffness unit_laminate_stiffness(const Material& m, const Layup& layup,
                                             double shear_correction = 5.0 / 6.0);

// Mid-surface generalised strains of FSDT (u = u0 + z phi_x, v = v0 + z phi_y):
// membrane (u0,x, v0,y, u0,y + v0,x), curvature (phi_x,x, phi_y,y, phi_x,y + phi_y,x),
// shear (w,y + phi_y, w,x + phi_x).
struct GeneralizedStrains {
  Eigen::Vector3d membrane = Eigen::Vector3d::Zero();
  Eigen::Vector3d curvature = Eigen::Vector3d::Zero();
  Eigen::Vector2d shear = Eigen::Vector2d::Zero();
};

// Strain and stress of one ply at one height z (-h/2 <= z <= h/2).
struct PlyPointState {
  int ply = 0;                    // index in Layup::angles_deg
  double z = 0.0;                 // m
  Eigen::Vector3d strain_xy;      // (eps_xx, eps_yy, gamma_xy), plate axes
  Eigen::Vector3d strain_12;      // (eps_11, eps_22, gamma_12), material axes
  Eigen::Vector3d stress_xy;      // (s_xx, s_yy, t_xy), Pa
  Eigen::Vector3d stress_12;      // (s_11, s_22, t_12), Pa
  Eigen::Vector2d shear_stress;   // (t_yz, t_xz) from the constitutive law (constant per ply), Pa
  std::optional<double> tsai_wu;  // failure index (>= 1: failure), if strengths are given
};

PlyPointState ply_state(const Material& m, const Layup& layup, double h,
                        const GeneralizedStrains& strains, double z);
// Every ply's state at its bottom and top faces (2 entries a ply, bottom ply first).
std::vector<PlyPointState> ply_states(const Material& m, const Layup& layup, double h,
                                      const GeneralizedStrains& strains);

// Tsai-Wu failure index F1 s1 + F2 s2 + F11 s1^2 + F22 s2^2 + F66 t12^2 + 2 F12 s1 s2, with the
// interaction F12 = f12 sqrt(F11 F22) (f12 = -1/2 by default, Tsai & Hahn).
double tsai_wu_index(const Strengths& s, const Eigen::Vector3d& stress_12,
                     double interaction_f12 = -0.5);

// Maximum-stress failure index: the largest of s1/Xt (s1 > 0) or -s1/Xc, s2/Yt or -s2/Yc and
// |t12|/S12 (>= 1: failure; Jones 1999 sec. 2.9.2).
double max_stress_index(const Strengths& s, const Eigen::Vector3d& stress_12);

}  // namespace fem
