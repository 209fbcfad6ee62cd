// Which DOF each boundary condition constrains (internal header).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "fem/plate_model.hpp"
#include "mesh_geometry.hpp"

namespace fem {

// true for every constrained DOF, full-vector numbering 5 node + component.
std::vector<bool> constrained_mask(const MeshGeometry& geometry, Boundary boundary);

// The free DOF numbered in DOF order (with nodes numbered across the chord first the band is
// narrow): equation_of_dof[k] is -1 for a constrained DOF.
struct FreeDofNumbering {
  std::vector<int> equation_of_dof;
  int count = 0;
};
FreeDofNumbering number_free_dofs(const std::vector<bool>& constrained);

// Equation numbers of element e's 45 local DOF (-1 where constrained).
std::array<int, 45> element_equations(const Mesh& mesh, std::size_t e, const std::vector<int>& equation_of_dof);

}  // namespace fem
