// Consistent nodal loads: f_a = integral of N_a q over the area (pressure) or along an edge
// (line load), on the transverse DOF w.
#include <cmath>
#include <stdexcept>

#include "fem/plate_model.hpp"
#include "loads.hpp"
#include "mesh_geometry.hpp"

namespace fem {
namespace {

bool on_edge(const MeshGeometry& g, int node, Edge edge) {
  switch (edge) {
    case Edge::x_min: return g.on_x_min(node);
    case Edge::x_max: return g.on_x_max(node);
    case Edge::y_min: return g.on_y_min(node);
    case Edge::y_max: return g.on_y_max(node);
  }
  return false;
}

// Calls visit(node, N_k * |dx/ds| * weight, x, y) at the 3 Gauss points of every element edge
// lying on the given boundary edge.
template <class Visit>
void for_each_edge_point(const MeshGeometry& g, Edge edge, Visit&& visit) {
  for (const auto& conn : g.mesh.elements) {
    for (const auto& local : quad9::kEdgeNodes) {
      std::array<int, 3> nodes{};
      bool all_on = true;
      for (std::size_t k = 0; k < 3; ++k) {
        nodes[k] = conn[static_cast<std::size_t>(local[k])];
        all_on = all_on && on_edge(g, nodes[k], edge);
      }
      if (!all_on) continue;
      for (const auto& [s, w] : quad9::kGaussLine3) {
        const auto L = quad9::line3(s);
        Eigen::Vector2d pos = Eigen::Vector2d::Zero(), tangent = Eigen::Vector2d::Zero();
        for (std::size_t k = 0; k < 3; ++k) {
          const auto& p = g.mesh.nodes[static_cast<std::size_t>(nodes[k])];
          pos += L.N[k] * p;
          tangent += L.dN[k] * p;
        }
        for (std::size_t k = 0; k < 3; ++k) visit(nodes[k], L.N[k] * tangent.norm() * w, pos.x(), pos.y());
      }
    }
  }
}

}  // namespace

Eigen::VectorXd pressure_load(const MeshGeometry& geometry, const std::function<double(double x, double y)>& q) {
  const auto& mesh = geometry.mesh;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(kDofPerNode * mesh.num_nodes());
  for (std::size_t e = 0; e < mesh.elements.size(); ++e)
    for (const auto& g : geometry.elements[e].full) {
      const double qw = q(g.x, g.y) * g.weight_detJ;
      for (int a = 0; a < 9; ++a) f(dof_index(mesh.elements[e][static_cast<std::size_t>(a)], kW)) += g.N(a) * qw;
    }
  if (!f.allFinite()) throw std::invalid_argument("pressure load is not finite");
  return f;
}

Eigen::VectorXd line_load(const MeshGeometry& geometry, Edge edge, const std::function<double(double x, double y)>& q) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(kDofPerNode * geometry.mesh.num_nodes());
  for_each_edge_point(geometry, edge, [&](int node, double weight, double x, double y) {
    f(dof_index(node, kW)) += weight * q(x, y);
  });
  if (!f.allFinite()) throw std::invalid_argument("line load is not finite");
  return f;
}

Eigen::VectorXd tip_line_load(const MeshGeometry& geometry, double total_force) {
  // Edge length at x = x_max, integrated the same way as the load (exact for straight edges).
  double length = 0.0;
  for_each_edge_point(geometry, Edge::x_max, [&](int, double weight, double, double) { length += weight; });
  if (!(length > 0.0)) throw std::invalid_argument("mesh has no element edge at x = x_max");
  return line_load(geometry, Edge::x_max, [&](double, double) { return total_force / length; });
}

// The model's and the assembler's loads are the same mesh-only integrals.
Eigen::VectorXd PlateModel::pressure_load(const std::function<double(double x, double y)>& q) const {
  return fem::pressure_load(*geometry_, q);
}
Eigen::VectorXd PlateModel::line_load(Edge edge, const std::function<double(double x, double y)>& q) const {
  return fem::line_load(*geometry_, edge, q);
}
Eigen::VectorXd PlateModel::tip_line_load(double total_force) const { return fem::tip_line_load(*geometry_, total_force); }

Eigen::VectorXd PlateAssembler::pressure_load(const std::function<double(double x, double y)>& q) const {
  return fem::pressure_load(*geometry_, q);
}
Eigen::VectorXd PlateAssembler::line_load(Edge edge, const std::function<double(double x, double y)>& q) const {
  return fem::line_load(*geometry_, edge, q);
}
Eigen::VectorXd PlateAssembler::tip_line_load(double total_force) const {
  return fem::tip_line_load(*geometry_, total_force);
}

}  // namespace fem
