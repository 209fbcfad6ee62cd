// The plate model of one blade (the paper's Fig. 1) and the two transfers of the loop of Fig. 2:
// section loads -> nodal forces, and plate displacements -> elastic twist per blade element.
//
// Plate axes: x along the span from the hub radius (x = 0, clamped) to the tip; y across the
// chord, positive toward the LEADING edge, y = 0 on the pitch axis (a straight line: the
// leading edge is at y = a c, the trailing edge at y = -(1 - a) c, a = pitch_axis_over_c);
// z = x cross y, which is then the blade's suction (thrust) side. So fem's ply angle, measured
// from +x toward +y, is measured from the span axis toward the leading edge, and a rotation
// about +x that lifts the leading edge toward +z (nose-up, increasing beta) is positive:
//     twist = +dw/dy  (least-squares slope across the chord at the element's mid-span).
// With +theta toward the leading edge, upward bending gives nose-down twist (wash-out) and -theta
// nose-up: the sign the paper's Table 1 implies (max C_T at theta = -22.9 deg).
// Each blade element is one finite element along the span (its mesh boundaries are the element's
// annulus r_inner..r_outer of bem::blade_elements) and chord_elements across the chord.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "bem/bem.hpp"
#include "fem/fem.hpp"
#include "propopt/coupling/case.hpp"

namespace propopt {

// One blade element's aerodynamic load for the plate: the normal force (N, toward +z) and the
// moment about the pitch axis (N m, nose-up positive) that it exerts.
struct SectionLoad {
  double force_N = 0.0;
  double moment_Nm = 0.0;
};

// Section load of a bem element: F = normal_force * dr at x_cp; the moment arm about the pitch
// axis is (a - x_cp/c) c, positive when the centre of pressure is ahead of the axis.
SectionLoad section_load(const bem::ElementLoads& e, double pitch_axis_over_c);

// Thickness fraction t/t_max at chord fraction xi from the leading edge (before the edge floor).
double chordwise_thickness_fraction(ChordwiseThickness shape, double xi);

struct ElasticState {
  std::vector<double> twist_rad;     // per blade element, nose-up positive
  std::vector<double> deflection_m;  // w at the pitch axis, per blade element
};

// Mesh, thickness, load basis and read-out rows of the blade: built once per case.
class BladeGeometry {
 public:
  BladeGeometry(const bem::Propeller& propeller, const StructureSettings& settings, int blade_elements);

  const fem::Mesh& mesh() const { return mesh_; }
  int blade_elements() const { return static_cast<int>(radius_.size()); }
  const std::vector<double>& radius_m() const { return radius_; }  // element mid-span radii
  const fem::PlateAssembler& assembler() const { return *assembler_; }
  // Assembles and factors the clamped plate of one laminate (thread-safe: several threads may
  // factor laminates at once).
  fem::PlateModel factor(const fem::Material& material, const fem::Layup& layup,
                         const fem::PlateSettings& settings) const;

  // Nodal forces whose resultant and moment about the pitch axis equal each section's exactly:
  // per element a uniform pressure plus a pressure linear across the chord (consistent loads),
  // scaled by the 2x2 solve of [R1 R2; M1 M2] [a; b] = [F; M].
  Eigen::VectorXd nodal_loads(std::span<const SectionLoad> loads) const;
  // Total force (+z) and moment about the pitch axis (sum of f_z y) of a nodal force vector.
  SectionLoad resultant(const Eigen::VectorXd& nodal) const;

  ElasticState elastic_state(const Eigen::VectorXd& u, TwistMeasure measure) const;

  // Centrifugal stiffening. The plate's x is r - r_hub (x = 0 the clamped root at the hub radius).
  // Cross-section area A(x) = integral of the plate's thickness across the chord, with the plate
  // model's own interpolation (9-node Lagrange: quadratic along the span between the element's
  // three node rows, quadratic across each chord element, so Simpson's rule per chord element is
  // exact).
  double section_area(double x) const;  // m^2
  double thickness_at(double x, double y) const;  // m, the plate model's interpolation
  double span_length() const { return x_hi_.back(); }
  double hub_radius() const { return r_hub_; }
  // Spanwise centrifugal force at station x (N): the blade mass outboard of x times omega^2 times
  // its centroid radius, F(x) = rho omega^2 integral_x^L A(s) (r_hub + s) ds (3-point Gauss per
  // element piece: exact, the integrand is a quartic in s).
  double centrifugal_force(double x, double density, double omega) const;

 private:
  struct LoadBasis {  // consistent w-forces of the two unit pressures of one element
    std::vector<int> dofs;
    std::vector<double> uniform, linear;
    double R1 = 0, M1 = 0, R2 = 0, M2 = 0;
  };
  void build_load_basis();

  fem::Mesh mesh_;
  std::unique_ptr<fem::PlateAssembler> assembler_;
  int element_at(double x) const;  // the span element holding x (clamped to the blade)
  struct ChordRow { std::vector<double> t, y; };  // thickness and y at the chord nodes' lines, at x
  ChordRow chord_row(double x) const;
  double first_moment(double x_from, double x_to) const;  // integral A(s) (r_hub + s) ds, within one element

  double r_hub_ = 0.0;
  std::vector<double> radius_, x_lo_, x_hi_;
  std::vector<double> outboard_moment_;  // integral_{x_lo_[e]}^L A r ds per element (m^4)
  std::vector<LoadBasis> basis_;
  std::vector<std::vector<int>> midspan_row_;  // nodes of each element's mid-span row, TE to LE
};

// The spanwise membrane prestress of the rotating blade for fem::PlateSettings::prestress_nx:
// N_x(x, y) = F(x) t(x, y) / A(x) (N/m, tension positive): the centrifugal force F carried as a
// uniform stress over the cross-section, so that it acts at the section's centroid; omega in rad/s.
std::function<double(double x, double y)> centrifugal_prestress(std::shared_ptr<const BladeGeometry> geometry,
                                                                double density, double omega);


// The factored plate of one laminate (or of the metal blade).
class BladeStructure {
 public:
  BladeStructure(std::shared_ptr<const BladeGeometry> geometry, fem::PlateModel model,
                 TwistMeasure measure, std::vector<double> ply_angles_deg);
  // Elastic state under the section loads: one back-substitution.
  ElasticState respond(std::span<const SectionLoad> loads) const;
  const fem::PlateModel& plate() const { return model_; }
  const std::vector<double>& ply_angles_deg() const { return ply_angles_; }
  const BladeGeometry& geometry() const { return *geometry_; }

 private:
  std::shared_ptr<const BladeGeometry> geometry_;
  fem::PlateModel model_;
  TwistMeasure measure_;
  std::vector<double> ply_angles_;
};

}  // namespace propopt
