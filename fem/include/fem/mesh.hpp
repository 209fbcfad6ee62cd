// Meshes of 9-node Lagrange quadrilaterals: a rectangle and a blade planform (the paper's Fig. 1).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace fem {

// Element node order (natural coordinates xi along the first grid direction, eta along the second):
//   3 --- 6 --- 2        corners 0..3 counter-clockwise, mid-sides 4 (0-1), 5 (1-2), 6 (2-3), 7 (3-0),
//   |           |        centre 8.
//   7     8     5
//   |           |
//   0 --- 4 --- 1
// A structured grid stores node(i, j) with i = 0..2*span_elements along x (span) and
// j = 0..2*chord_elements along y (chord), numbered across the chord first (narrow band).
// Elements and nodes may also be given in any other order: the solver does not depend on it.
struct Mesh {
  std::vector<Eigen::Vector2d> nodes;
  std::vector<double> thickness;  // per node (m), set by the caller; interpolated quadratically
  std::vector<std::array<int, 9>> elements;
  int span_elements = 0, chord_elements = 0;  // 0 for an unstructured node order

  int node_at(int i, int j) const;  // structured grids only; throws std::out_of_range
  int num_nodes() const { return static_cast<int>(nodes.size()); }
  void set_uniform_thickness(double h);
  // h(x) = h_root + (h_tip - h_root) (x - x_min) / (x_max - x_min) at every node.
  void set_linear_thickness_along_x(double h_root, double h_tip);
  void validate() const;  // sizes consistent, indices in range, thickness >= 0, positive Jacobians
};

// Rectangle [0, length] x [0, width], span_elements along x, chord_elements along y.
// Thickness is left zero: call set_uniform_thickness or set_linear_thickness_along_x.
Mesh rectangle_mesh(double length, double width, int span_elements, int chord_elements);

// One boundary between blade elements along the span: x is the spanwise coordinate (e.g. radius
// measured from the root). The chord spans y_leading_edge .. y_leading_edge + chord: the field is
// the edge at the SMALLER y, whichever physical edge that is (the coupling code puts +y toward the
// physical leading edge and passes the trailing edge here). Ply angles are measured from +x
// toward +y.
struct PlanformStation {
  double x;
  double y_leading_edge;
  double chord;
};
// One finite element along the span per pair of consecutive boundaries, chord_elements across;
// mid-side nodes interpolated linearly between the boundaries, nodes evenly spaced along the chord.
Mesh blade_mesh(const std::vector<PlanformStation>& element_boundaries, int chord_elements);

// The same mesh with nodes renumbered by new_index[old] (and elements kept): for testing that
// results do not depend on node order.
Mesh renumbered(const Mesh& mesh, const std::vector<int>& new_index);

}  // namespace fem
