// Isoparametric mapping of the 9-node element at the Gauss points.
#include "mesh_geometry.hpp"
#include "propopt/common/number_text.hpp"

#include "factorization.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fem {

GaussPointData evaluate_at(const Mesh& mesh, int element, double xi, double eta) {
  const auto s = quad9::shape(xi, eta);
  const auto& conn = mesh.elements[static_cast<std::size_t>(element)];
  // J = [x,xi y,xi; x,eta y,eta]; [N,x; N,y] = J^-1 [N,xi; N,eta].
  Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
  GaussPointData g;
  for (int a = 0; a < quad9::kNodes; ++a) {
    const auto n = static_cast<std::size_t>(conn[static_cast<std::size_t>(a)]);
    const auto& p = mesh.nodes[n];
    J(0, 0) += s.dN_dxi(a) * p.x();
    J(0, 1) += s.dN_dxi(a) * p.y();
    J(1, 0) += s.dN_deta(a) * p.x();
    J(1, 1) += s.dN_deta(a) * p.y();
    g.x += s.N(a) * p.x();
    g.y += s.N(a) * p.y();
    g.h += s.N(a) * mesh.thickness[n];
  }
  const double det = J.determinant();
  if (!(det > 0.0))
    throw std::invalid_argument("mesh element " + std::to_string(element) + " has a non-positive Jacobian");
  const Eigen::Matrix2d Jinv = J.inverse();
  g.N = s.N;
  g.dN_dx = Jinv(0, 0) * s.dN_dxi + Jinv(0, 1) * s.dN_deta;
  g.dN_dy = Jinv(1, 0) * s.dN_dxi + Jinv(1, 1) * s.dN_deta;
  g.weight_detJ = det;  // the caller multiplies by the Gauss weight
  return g;
}

MeshGeometry::MeshGeometry(Mesh m) : mesh(std::move(m)), band_storage(std::make_shared<BandStoragePool>()) {
  mesh.validate();
  x_min = x_max = mesh.nodes.front().x();
  y_min = y_max = mesh.nodes.front().y();
  for (const auto& p : mesh.nodes) {
    x_min = std::min(x_min, p.x());
    x_max = std::max(x_max, p.x());
    y_min = std::min(y_min, p.y());
    y_max = std::max(y_max, p.y());
  }
  tolerance = 1e-9 * std::max(x_max - x_min, y_max - y_min);
  const auto full = quad9::gauss_rule(3), reduced = quad9::gauss_rule(2);
  elements.resize(mesh.elements.size());
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    for (const auto& gp : full) {
      auto g = evaluate_at(mesh, static_cast<int>(e), gp.xi, gp.eta);
      g.weight_detJ *= gp.weight;
      elements[e].full.push_back(g);
    }
    for (const auto& gp : reduced) {
      auto g = evaluate_at(mesh, static_cast<int>(e), gp.xi, gp.eta);
      g.weight_detJ *= gp.weight;
      elements[e].reduced.push_back(g);
    }
  }
}

MeshGeometry::Location MeshGeometry::locate(double x, double y) const {
  const Eigen::Vector2d target(x, y);
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    const auto& conn = mesh.elements[e];
    double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
    for (int n : conn) {
      const auto& p = mesh.nodes[static_cast<std::size_t>(n)];
      lo_x = std::min(lo_x, p.x()); hi_x = std::max(hi_x, p.x());
      lo_y = std::min(lo_y, p.y()); hi_y = std::max(hi_y, p.y());
    }
    if (x < lo_x - tolerance || x > hi_x + tolerance || y < lo_y - tolerance || y > hi_y + tolerance) continue;
    // Newton iteration on x(xi, eta) = target from the element centre.
    Eigen::Vector2d xi(0.0, 0.0);
    for (int it = 0; it < 30; ++it) {
      const auto s = quad9::shape(xi(0), xi(1));
      Eigen::Vector2d pos = Eigen::Vector2d::Zero();
      Eigen::Matrix2d J = Eigen::Matrix2d::Zero();  // d(x, y)/d(xi, eta)
      for (int a = 0; a < quad9::kNodes; ++a) {
        const auto& p = mesh.nodes[static_cast<std::size_t>(conn[static_cast<std::size_t>(a)])];
        pos += s.N(a) * p;
        J.col(0) += s.dN_dxi(a) * p;
        J.col(1) += s.dN_deta(a) * p;
      }
      const Eigen::Vector2d step = J.inverse() * (target - pos);
      xi += step;
      if (step.norm() < 1e-13) break;
    }
    const double slack = 1e-8;
    if (std::abs(xi(0)) <= 1.0 + slack && std::abs(xi(1)) <= 1.0 + slack)
      return Location{static_cast<int>(e), std::clamp(xi(0), -1.0, 1.0), std::clamp(xi(1), -1.0, 1.0)};
  }
  throw std::out_of_range("point (" + propopt_common::shown_number(x) + ", " + propopt_common::shown_number(y) + ") is not inside the mesh");
}

}  // namespace fem
