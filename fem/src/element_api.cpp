// Element-level access for tests and diagnostics (fem/element.hpp).
#include "fem/element.hpp"

#include <stdexcept>

#include "element_matrix.hpp"
#include "mesh_geometry.hpp"

namespace fem {

Eigen::MatrixXd element_stiffness(const Mesh& mesh, int element, const Material& material, const Layup& layup,
                                  const PlateSettings& settings) {
  const MeshGeometry geometry(mesh);
  if (element < 0 || element >= static_cast<int>(mesh.elements.size()))
    throw std::invalid_argument("element index out of range");
  ElementMatrix K;
  element_matrix(geometry.elements[static_cast<std::size_t>(element)], element_laminate(material, layup, settings),
                 settings.shear_integration, K);
  if (settings.prestress_nx) add_prestress_stiffness(geometry.elements[static_cast<std::size_t>(element)], settings.prestress_nx, K);
  return K;
}

Eigen::MatrixXd assembled_stiffness(const Mesh& mesh, const Material& material, const Layup& layup,
                                    const PlateSettings& settings) {
  const MeshGeometry geometry(mesh);
  const auto laminate = element_laminate(material, layup, settings);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(kDofPerNode * mesh.num_nodes(), kDofPerNode * mesh.num_nodes());
  ElementMatrix Ke;
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    element_matrix(geometry.elements[e], laminate, settings.shear_integration, Ke);
    if (settings.prestress_nx) add_prestress_stiffness(geometry.elements[e], settings.prestress_nx, Ke);
    const auto& conn = mesh.elements[e];
    for (int a = 0; a < 9; ++a)
      for (int b = 0; b < 9; ++b)
        K.block<5, 5>(dof_index(conn[static_cast<std::size_t>(a)], 0), dof_index(conn[static_cast<std::size_t>(b)], 0)) +=
            Ke.block<5, 5>(5 * a, 5 * b);
  }
  return K;
}

}  // namespace fem
