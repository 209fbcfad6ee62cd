// Plate model of the blade, load transfer and twist extraction (blade_structure.hpp).
#include "propopt/coupling/blade_structure.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <stdexcept>

#include "propopt/coupling/stop_check.hpp"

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
  r_hub_ = r_hub;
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
  outboard_moment_.assign(static_cast<std::size_t>(blade_elements) + 1, 0.0);
  for (int e = blade_elements - 1; e >= 0; --e)
    outboard_moment_[static_cast<std::size_t>(e)] = outboard_moment_[static_cast<std::size_t>(e) + 1] +
                                                    first_moment(x_lo_[static_cast<std::size_t>(e)], x_hi_[static_cast<std::size_t>(e)]);
}

int BladeGeometry::element_at(double x) const {
  for (std::size_t e = 0; e + 1 < x_hi_.size(); ++e)
    if (x <= x_hi_[e]) return static_cast<int>(e);
  return blade_elements() - 1;
}

BladeGeometry::ChordRow BladeGeometry::chord_row(double x) const {
  const int e = element_at(x);
  const auto ue = static_cast<std::size_t>(e);
  const double xi = std::clamp(2.0 * (x - x_lo_[ue]) / (x_hi_[ue] - x_lo_[ue]) - 1.0, -1.0, 1.0);
  // Quadratic Lagrange weights of the element's node rows 2e, 2e+1, 2e+2 (fem's shape functions).
  const std::array<double, 3> L = fem::quad9::line3(xi).N;
  const int nj = 2 * mesh_.chord_elements + 1;
  ChordRow row{std::vector<double>(static_cast<std::size_t>(nj)), std::vector<double>(static_cast<std::size_t>(nj))};
  for (int j = 0; j < nj; ++j)
    for (int k = 0; k < 3; ++k) {
      const int node = mesh_.node_at(2 * e + k, j);
      row.t[static_cast<std::size_t>(j)] += L[static_cast<std::size_t>(k)] * mesh_.thickness[static_cast<std::size_t>(node)];
      row.y[static_cast<std::size_t>(j)] += L[static_cast<std::size_t>(k)] * mesh_.nodes[static_cast<std::size_t>(node)].y();
    }
  return row;
}

double BladeGeometry::section_area(double x) const {
  const ChordRow row = chord_row(x);
  double area = 0.0;  // Simpson per chord element: exact for the quadratic thickness across it
  for (std::size_t m = 0; m + 2 < row.t.size(); m += 2)
    area += (row.y[m + 2] - row.y[m]) / 6.0 * (row.t[m] + 4.0 * row.t[m + 1] + row.t[m + 2]);
  return area;
}

double BladeGeometry::thickness_at(double x, double y) const {
  const ChordRow row = chord_row(x);
  // The chord element holding y (nodes run in increasing y), then its quadratic interpolation.
  std::size_t m = 0;
  while (m + 4 < row.y.size() && y > row.y[m + 2]) m += 2;
  const double eta = std::clamp(2.0 * (y - row.y[m]) / (row.y[m + 2] - row.y[m]) - 1.0, -1.0, 1.0);
  const auto L = fem::quad9::line3(eta).N;
  return L[0] * row.t[m] + L[1] * row.t[m + 1] + L[2] * row.t[m + 2];
}

double BladeGeometry::first_moment(double x_from, double x_to) const {
  // 3-point Gauss-Legendre on [x_from, x_to] inside one element: A(s) is cubic (quadratic
  // thickness times linear chord), A r quartic, the rule exact to degree 5.
  const double mid = 0.5 * (x_from + x_to), half = 0.5 * (x_to - x_from);
  double sum = 0.0;
  for (const auto& point : fem::quad9::kGaussLine3) {
    const double s = mid + half * point.s;
    sum += point.weight * section_area(s) * (r_hub_ + s);
  }
  return half * sum;
}

double BladeGeometry::centrifugal_force(double x, double density, double omega) const {
  const double xc = std::clamp(x, 0.0, span_length());
  const auto ue = static_cast<std::size_t>(element_at(xc));
  // Evaluate the partial element at its own interpolation (element_at picks the element whose
  // x_hi is the first >= x, so the Gauss points stay inside element e).
  const double moment = outboard_moment_[ue + 1] + first_moment(xc, x_hi_[ue]);
  return density * omega * omega * moment;
}

std::function<double(double x, double y)> centrifugal_prestress(std::shared_ptr<const BladeGeometry> geometry,
                                                                double density, double omega) {
  if (!(density > 0.0) || !std::isfinite(omega))
    throw std::invalid_argument("centrifugal prestress: density must be > 0 and omega finite");
  // A uniform centrifugal stress sigma = F / A over the cross-section: N_x = sigma t(x, y), whose
  // resultant is F and whose line of action passes through the section's centroid.
  return [geometry = std::move(geometry), density, omega](double x, double y) {
    return geometry->centrifugal_force(x, density, omega) * geometry->thickness_at(x, y) / geometry->section_area(x);
  };
}

void BladeGeometry::build_load_basis() {
  // Consistent loads depend on the mesh only: fem integrates them without a stiffness.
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
    check_stop();  // each element integrates over the whole mesh: O(n^2) in all, minutes at 10^4 elements
    const auto inside = [&](double x) { return x > x_lo_[e] && x < x_hi_[e]; };
    const Eigen::VectorXd f1 = assembler_->pressure_load([&](double x, double) { return inside(x) ? 1.0 : 0.0; });
    const Eigen::VectorXd f2 =
        assembler_->pressure_load([&](double x, double y) { return inside(x) ? y - centre(e, x) : 0.0; });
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

fem::PlateModel BladeGeometry::factor(const fem::Material& material, const fem::Layup& layup,
                                      const fem::PlateSettings& settings) const {
  return assembler_->model(material, layup, fem::Boundary::clamped_root, settings);
}

ElasticState BladeStructure::respond(std::span<const SectionLoad> loads) const {
  const Eigen::VectorXd f = geometry_->nodal_loads(loads);
  const Eigen::VectorXd u = model_.solve(f);  // thread-safe: fem's LAPACK needs no lock
  return geometry_->elastic_state(u, measure_);
}

}  // namespace propopt
