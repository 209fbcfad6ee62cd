// Supports: the clamped root and the two simply supported conditions of the Navier solutions
// (reference/fe-benchmarks/README.md). SS1 fixes the in-plane displacement tangent to each
// edge, SS2 the one normal to it; both fix w and the rotation about the edge normal's
// perpendicular (phi_y on x-edges, phi_x on y-edges).
#include "supports.hpp"

#include <algorithm>
#include <stdexcept>

#include "fem/element.hpp"

namespace fem {

std::vector<bool> constrained_mask(const MeshGeometry& geometry, Boundary boundary) {
  const int n = geometry.mesh.num_nodes();
  std::vector<bool> fixed(static_cast<std::size_t>(kDofPerNode * n), false);
  auto fix = [&fixed](int node, int component) { fixed[static_cast<std::size_t>(dof_index(node, component))] = true; };
  for (int node = 0; node < n; ++node) {
    const bool x_edge = geometry.on_x_min(node) || geometry.on_x_max(node);
    const bool y_edge = geometry.on_y_min(node) || geometry.on_y_max(node);
    switch (boundary) {
      case Boundary::clamped_root:
        if (geometry.on_x_min(node))
          for (int c = 0; c < kDofPerNode; ++c) fix(node, c);
        break;
      case Boundary::simply_supported_ss1:
        if (x_edge) { fix(node, kW); fix(node, kV); fix(node, kPhiY); }
        if (y_edge) { fix(node, kW); fix(node, kU); fix(node, kPhiX); }
        break;
      case Boundary::simply_supported_ss2:
        if (x_edge) { fix(node, kW); fix(node, kU); fix(node, kPhiY); }
        if (y_edge) { fix(node, kW); fix(node, kV); fix(node, kPhiX); }
        break;
      case Boundary::none:
        break;
    }
  }
  return fixed;
}

std::vector<int> constrained_dofs(const Mesh& mesh, Boundary boundary) {
  const MeshGeometry geometry(mesh);
  const auto mask = constrained_mask(geometry, boundary);
  std::vector<int> out;
  for (std::size_t k = 0; k < mask.size(); ++k)
    if (mask[k]) out.push_back(static_cast<int>(k));
  return out;
}

FreeDofNumbering number_free_dofs(const std::vector<bool>& constrained) {
  FreeDofNumbering n;
  n.equation_of_dof.assign(constrained.size(), -1);
  for (std::size_t k = 0; k < constrained.size(); ++k)
    if (!constrained[k]) n.equation_of_dof[k] = n.count++;
  return n;
}

std::array<int, 45> element_equations(const Mesh& mesh, std::size_t e, const std::vector<int>& equation_of_dof) {
  std::array<int, 45> eq{};
  const auto& conn = mesh.elements[e];
  for (int a = 0; a < 9; ++a)
    for (int c = 0; c < kDofPerNode; ++c)
      eq[static_cast<std::size_t>(5 * a + c)] =
          equation_of_dof[static_cast<std::size_t>(dof_index(conn[static_cast<std::size_t>(a)], c))];
  return eq;
}

}  // namespace fem
