// Element-level access for tests and diagnostics: the 45 x 45 stiffness of one element and the
// dense assembled stiffness of a (small) mesh, before and after the supports are applied.
#pragma once

#include <Eigen/Core>

#include "fem/laminate.hpp"
#include "fem/mesh.hpp"
#include "fem/plate_model.hpp"

namespace fem {

// Stiffness of element e, local DOF 5*a + component (a = element node 0..8).
Eigen::MatrixXd element_stiffness(const Mesh& mesh, int element, const Material& material,
                                  const Layup& layup, const PlateSettings& settings = {});

// Dense K of the whole mesh, size 5*num_nodes, no supports (for eigenvalue checks on small meshes).
Eigen::MatrixXd assembled_stiffness(const Mesh& mesh, const Material& material, const Layup& layup,
                                    const PlateSettings& settings = {});

// Indices of the DOF a boundary condition constrains (sorted, full-vector numbering).
std::vector<int> constrained_dofs(const Mesh& mesh, Boundary boundary);

}  // namespace fem
