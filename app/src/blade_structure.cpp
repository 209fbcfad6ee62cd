// Plate model of the blade, load transfer and twist extraction (blade_structure.hpp).
#include "blade_structure.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>
#include <stdexcept>

namespace propopt {

SectionLoad section_load(const bem::ElementLoads& e, double pitch_axis_over_c) {
  SectionLoad load;
  load.force_N = e.normal_force * e.dr;
  load.moment_Nm = load.force_N * (pitch_axis_over_c - e.x_cp_over_c) * e.chord;
  return load;
}

double chordwise_thickness_fraction(ChordwiseThickness shape, double xi) {
  switch (shape) {
    case ChordwiseThickness::uniform:
      return 1.0;
    case ChordwiseThickness::parabolic:
      return 4.0 * xi * (1.0 - xi);
    case ChordwiseThickness::naca4: {
      // Half-thickness y_t / t = 5 (0.2969 sqrt(xi) - 0.1260 xi - 0.3516 xi^2 + 0.2843 xi^3
      // - 0.1015 xi^4) (Abbott & von Doenhoff eq. 6.2); its maximum 2 y_t = t is at xi = 0.3.
      const double p = 0.2969 * std::sqrt(xi) - 0.1260 * xi - 0.3516 * xi * xi +
                       0.2843 * xi * xi * xi - 0.1015 * xi * xi * xi * xi;
      return 10.0 * p;
    }
  }
  return 1.0;
}

BladeGeometry::BladeGeometry(const bem::Propeller& propeller, const StructureSettings& s,
                             int blade_elements) {
  const double R = propeller.radius();
  const double r_hub = propeller.hub_radius_over_R * R;
  const double a = s.pitch_axis_over_c;
  const auto elements = bem::blade_elements(propeller, blade_elements);
  std::vector<fem::PlanformStation> boundaries;
  auto station = [&](double r) {
    const double c = propeller.chord_over_D(r / R) * propeller.diameter;
    // fem's "y_leading_edge" is the edge at the smaller y: on this blade the trailing edge.
    return fem::PlanformStation{r - r_hub, -(1.0 - a) * c, c};
  };
  boundaries.push_back(station(elements.front().r_inner));
  for (const auto& e : elements) {
    boundaries.push_back(station(e.r_outer));
    radius_.push_back(e.r);
    x_lo_.push_back(e.r_inner - r_hub);
    x_hi_.push_back(e.r_outer - r_hub);
  }
  mesh_ = fem::blade_mesh(boundaries, s.chord_elements);

  // Thickness per node: t_max = scale (t/c) c at the node's radius, shaped across the chord.
  const int nj = 2 * s.chord_elements + 1;
  mesh_.thickness.assign(mesh_.nodes.size(), 0.0);
  for (int i = 0; i <= 2 * blade_elements; ++i) {
    const int te = mesh_.node_at(i, 0), le = mesh_.node_at(i, nj - 1);
    const double chord = mesh_.nodes[le].y() - mesh_.nodes[te].y();
    if (!(chord > 0.0)) throw std::invalid_argument("blade mesh: chord row " + std::to_string(i) + " is not positive");
    const double r = r_hub + mesh_.nodes[te].x();
    const double t_max = s.thickness_scale * propeller.t_over_c(std::min(r / R, 1.0)) * chord;
    for (int j = 0; j < nj; ++j) {
      const int node = mesh_.node_at(i, j);
      const double xi = (mesh_.nodes[le].y() - mesh_.nodes[node].y()) / chord;  // from the LE
      const double f = chordwise_thickness_fraction(s.chordwise_thickness, std::clamp(xi, 0.0, 1.0));
      mesh_.thickness[node] = t_max * std::max(f, s.edge_thickness_fraction);
    }
  }
  for (int e = 0; e < blade_elements; ++e) {
    std::vector<int> row;
    for (int j = 0; j < nj; ++j) row.push_back(mesh_.node_at(2 * e + 1, j));
    midspan_row_.push_back(std::move(row));
  }
  assembler_ = std::make_unique<fem::PlateAssembler>(mesh_);
  build_load_basis();
}

void BladeGeometry::build_load_basis() {
  // Consistent loads depend on the geometry only; any stiffness will do to get at pressure_load.
  const fem::PlateModel probe = factor(fem::Material::isotropic(1.0e9, 0.3), fem::Layup::single_layer(), {});
  const int n = blade_elements();
  basis_.assign(static_cast<std::size_t>(n), {});
  // Local chord centre at x: linear between the element's boundary rows (the planform is linear).
  auto centre = [&](int e, double x) {
    const int nj = 2 * mesh_.chord_elements + 1;
    auto mid = [&](int i) {
      return 0.5 * (mesh_.nodes[mesh_.node_at(i, 0)].y() + mesh_.nodes[mesh_.node_at(i, nj - 1)].y());
    };
    const double t = (x - x_lo_[e]) / (x_hi_[e] - x_lo_[e]);
    return (1.0 - t) * mid(2 * e) + t * mid(2 * e + 2);
  };
  for (int e = 0; e < n; ++e) {
    const auto inside = [&](double x) { return x > x_lo_[e] && x < x_hi_[e]; };
    const Eigen::VectorXd f1 = probe.pressure_load([&](double x, double) { return inside(x) ? 1.0 : 0.0; });
    const Eigen::VectorXd f2 =
        probe.pressure_load([&](double x, double y) { return inside(x) ? y - centre(e, x) : 0.0; });
    LoadBasis& b = basis_[static_cast<std::size_t>(e)];
    for (int node = 0; node < mesh_.num_nodes(); ++node) {
      const int dof = fem::dof_index(node, fem::kW);
      if (f1[dof] == 0.0 && f2[dof] == 0.0) continue;
      const double y = mesh_.nodes[node].y();
      b.dofs.push_back(dof);
      b.uniform.push_back(f1[dof]);
      b.linear.push_back(f2[dof]);
      b.R1 += f1[dof], b.M1 += f1[dof] * y, b.R2 += f2[dof], b.M2 += f2[dof] * y;
    }
  }
}

Eigen::VectorXd BladeGeometry::nodal_loads(std::span<const SectionLoad> loads) const {
  if (loads.size() != basis_.size())
    throw std::invalid_argument("nodal_loads: one section load per blade element expected");
  Eigen::VectorXd f = Eigen::VectorXd::Zero(fem::kDofPerNode * mesh_.num_nodes());
  for (std::size_t e = 0; e < basis_.size(); ++e) {
    const LoadBasis& b = basis_[e];
    // [R1 R2; M1 M2] [alpha; beta] = [F; M] (Cramer; R2 ~ 0 and M2 > 0, so det ~ R1 M2 > 0).
    const double det = b.R1 * b.M2 - b.R2 * b.M1;
    const double alpha = (loads[e].force_N * b.M2 - b.R2 * loads[e].moment_Nm) / det;
    const double beta = (b.R1 * loads[e].moment_Nm - b.M1 * loads[e].force_N) / det;
    for (std::size_t k = 0; k < b.dofs.size(); ++k) f[b.dofs[k]] += alpha * b.uniform[k] + beta * b.linear[k];
  }
  return f;
}

SectionLoad BladeGeometry::resultant(const Eigen::VectorXd& nodal) const {
  SectionLoad total;
  for (int node = 0; node < mesh_.num_nodes(); ++node) {
    const double fz = nodal[fem::dof_index(node, fem::kW)];
    total.force_N += fz;
    total.moment_Nm += fz * mesh_.nodes[node].y();
  }
  return total;
}

ElasticState BladeGeometry::elastic_state(const Eigen::VectorXd& u, TwistMeasure measure) const {
  ElasticState state;
  for (const auto& row : midspan_row_) {
    // Least-squares line w = w0 + slope y through the row's nodes: slope = twist (nose-up +),
    // w0 = deflection at the pitch axis (y = 0).
    double sy = 0, sw = 0, syy = 0, syw = 0, s_phi = 0;
    const double m = static_cast<double>(row.size());
    for (const int node : row) {
      const double y = mesh_.nodes[node].y();
      const double w = u[fem::dof_index(node, fem::kW)];
      sy += y, sw += w, syy += y * y, syw += y * w;
      s_phi += u[fem::dof_index(node, fem::kPhiY)];
    }
    const double slope = (m * syw - sy * sw) / (m * syy - sy * sy);
    const double w0 = (sw - slope * sy) / m;
    // FSDT: v = v0 + z phi_y, so phi_y ~ -dw/dy where shear strain is small.
    state.twist_rad.push_back(measure == TwistMeasure::chord_slope ? slope : -s_phi / m);
    state.deflection_m.push_back(w0);
  }
  return state;
}

BladeStructure::BladeStructure(std::shared_ptr<const BladeGeometry> geometry, fem::PlateModel model,
                               TwistMeasure measure, std::vector<double> ply_angles_deg)
    : geometry_(std::move(geometry)), model_(std::move(model)), measure_(measure), ply_angles_(std::move(ply_angles_deg)) {}

std::mutex& plate_lapack_lock() {
  static std::mutex lock;
  return lock;
}

fem::PlateModel BladeGeometry::factor(const fem::Material& material, const fem::Layup& layup,
                                      const fem::PlateSettings& settings) const {
  const std::lock_guard guard(plate_lapack_lock());
  return assembler_->model(material, layup, fem::Boundary::clamped_root, settings);
}

ElasticState BladeStructure::respond(std::span<const SectionLoad> loads) const {
  const Eigen::VectorXd f = geometry_->nodal_loads(loads);
  Eigen::VectorXd u;
  {
    const std::lock_guard guard(plate_lapack_lock());
    u = model_.solve(f);
  }
  return geometry_->elastic_state(u, measure_);
}

}  // namespace propopt
