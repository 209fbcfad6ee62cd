// Which DOF each boundary condition constrains (internal header).
#pragma once

#include <vector>

#include "fem/plate_model.hpp"
#include "mesh_geometry.hpp"

namespace fem {

// true for every constrained DOF, full-vector numbering 5 node + component.
std::vector<bool> constrained_mask(const MeshGeometry& geometry, Boundary boundary);

}  // namespace fem
