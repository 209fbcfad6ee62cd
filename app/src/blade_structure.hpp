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
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "bem/bem.hpp"
#include "case.hpp"
#include "fem/fem.hpp"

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
  // Assembles and factors the clamped plate of one laminate. Serialised with every other
  // factorization and solve of the process (see plate_lapack_lock()).
  fem::PlateModel factor(const fem::Material& material, const fem::Layup& layup,
                         const fem::PlateSettings& settings) const;

  // Nodal forces whose resultant and moment about the pitch axis equal each section's exactly:
  // per element a uniform pressure plus a pressure linear across the chord (consistent loads),
  // scaled by the 2x2 solve of [R1 R2; M1 M2] [a; b] = [F; M].
  Eigen::VectorXd nodal_loads(std::span<const SectionLoad> loads) const;
  // Total force (+z) and moment about the pitch axis (sum of f_z y) of a nodal force vector.
  SectionLoad resultant(const Eigen::VectorXd& nodal) const;

  ElasticState elastic_state(const Eigen::VectorXd& u, TwistMeasure measure) const;

 private:
  struct LoadBasis {  // consistent w-forces of the two unit pressures of one element
    std::vector<int> dofs;
    std::vector<double> uniform, linear;
    double R1 = 0, M1 = 0, R2 = 0, M2 = 0;
  };
  void build_load_basis();

  fem::Mesh mesh_;
  std::unique_ptr<fem::PlateAssembler> assembler_;
  std::vector<double> radius_, x_lo_, x_hi_;
  std::vector<LoadBasis> basis_;
  std::vector<std::vector<int>> midspan_row_;  // nodes of each element's mid-span row, TE to LE
};

// The system LAPACK may be OpenBLAS built without USE_LOCKING (Debian's openblas-serial), whose
// dpbtrf/dpbtrs race when two threads call them at once (OpenMathLib/OpenBLAS #2126): every
// factorization and back-substitution of the app holds this lock. The BEM part runs unlocked.
std::mutex& plate_lapack_lock();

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
