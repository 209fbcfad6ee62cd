// Ply failure indices of the blade in its converged coupled state (ply_stress.hpp).
#include "propopt/coupling/ply_stress.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace propopt {

Eigen::VectorXd centrifugal_nodal_loads(const BladeGeometry& geometry, double density, double omega) {
  // The consistent load of a distributed force is int N_a f dA whichever DOF it acts on, so the
  // transverse "pressure" rho h omega^2 r gives the spanwise nodal forces; moved from w to u.
  const double r_hub = geometry.hub_radius();
  const auto body_force = [&geometry, density, omega, r_hub](double x, double y) {
    return density * geometry.thickness_at(x, y) * omega * omega * (r_hub + x);
  };
  Eigen::VectorXd f = geometry.assembler().pressure_load(body_force);
  const int nodes = static_cast<int>(f.size()) / fem::kDofPerNode;
  for (int n = 0; n < nodes; ++n) {
    f(fem::dof_index(n, fem::kU)) = f(fem::dof_index(n, fem::kW));
    f(fem::dof_index(n, fem::kW)) = 0.0;
  }
  return f;
}

PlyFailure blade_ply_failure(const BladeStructure& blade, std::span<const SectionLoad> loads, double density,
                             double omega) {
  return blade_ply_failure(blade, loads, centrifugal_nodal_loads(blade.geometry(), density, omega));
}

PlyFailure blade_ply_failure(const BladeStructure& blade, std::span<const SectionLoad> loads,
                             const Eigen::VectorXd& centrifugal_load) {
  const fem::PlateModel& plate = blade.plate();
  if (!plate.material().strengths) throw std::invalid_argument("material.strengths is required for ply failure indices");
  const fem::Strengths strengths = *plate.material().strengths;
  const Eigen::VectorXd load = blade.geometry().nodal_loads(loads) + centrifugal_load;
  const Eigen::VectorXd u = plate.solve(load);
  // Both indices in one pass over the plies' states (each the largest over the same sequence).
  PlyFailure f;
  f.max_stress = -INFINITY;
  f.tsai_wu = plate.max_over_plies(u, [&](const fem::PlyPointState& st) {
    f.max_stress = std::max(f.max_stress, fem::max_stress_index(strengths, st.stress_12));
    return fem::tsai_wu_index(strengths, st.stress_12);
  });
  return f;
}

}  // namespace propopt
