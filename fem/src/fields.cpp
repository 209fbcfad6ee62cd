// Solution fields at a point: displacements, FSDT generalised strains, ply stresses, Tsai-Wu.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fem/plate_model.hpp"
#include "mesh_geometry.hpp"
#include "ply_matrices.hpp"

namespace fem {
namespace {

// Generalised strains from nodal values of element e at a point with shape data g.
GeneralizedStrains strains_from(const Mesh& mesh, int e, const GaussPointData& g, const Eigen::VectorXd& u) {
  GeneralizedStrains s;
  const auto& conn = mesh.elements[static_cast<std::size_t>(e)];
  for (int a = 0; a < 9; ++a) {
    const int n = conn[static_cast<std::size_t>(a)];
    const double uu = u(dof_index(n, kU)), vv = u(dof_index(n, kV)), ww = u(dof_index(n, kW));
    const double px = u(dof_index(n, kPhiX)), py = u(dof_index(n, kPhiY));
    const double nx = g.dN_dx(a), ny = g.dN_dy(a), na = g.N(a);
    s.membrane += Eigen::Vector3d(nx * uu, ny * vv, ny * uu + nx * vv);
    s.curvature += Eigen::Vector3d(nx * px, ny * py, ny * px + nx * py);
    s.shear += Eigen::Vector2d(ny * ww + na * py, nx * ww + na * px);
  }
  return s;
}

}  // namespace

Eigen::Matrix<double, 5, 1> PlateModel::displacement_at(const Eigen::VectorXd& u, double x, double y) const {
  if (u.size() != num_dofs()) throw std::invalid_argument("displacement vector has the wrong size");
  const auto loc = geometry_->locate(x, y);
  const auto s = quad9::shape(loc.xi, loc.eta);
  const auto& conn = geometry_->mesh.elements[static_cast<std::size_t>(loc.element)];
  Eigen::Matrix<double, 5, 1> d = Eigen::Matrix<double, 5, 1>::Zero();
  for (int a = 0; a < 9; ++a) d += s.N(a) * u.segment<5>(dof_index(conn[static_cast<std::size_t>(a)], 0));
  return d;
}

double PlateModel::w_at(const Eigen::VectorXd& u, double x, double y) const { return displacement_at(u, x, y)(kW); }

double PlateModel::thickness_at(double x, double y) const {
  const auto loc = geometry_->locate(x, y);
  return evaluate_at(geometry_->mesh, loc.element, loc.xi, loc.eta).h;
}

GeneralizedStrains PlateModel::strains_at(const Eigen::VectorXd& u, double x, double y) const {
  if (u.size() != num_dofs()) throw std::invalid_argument("displacement vector has the wrong size");
  const auto loc = geometry_->locate(x, y);
  return strains_from(geometry_->mesh, loc.element, evaluate_at(geometry_->mesh, loc.element, loc.xi, loc.eta), u);
}

std::vector<PlyPointState> PlateModel::ply_states_at(const Eigen::VectorXd& u, double x, double y) const {
  return ply_states(material_, layup_, thickness_at(x, y), strains_at(u, x, y));
}

double PlateModel::max_tsai_wu(const Eigen::VectorXd& u) const {
  if (!material_.strengths) throw std::invalid_argument("material has no strengths: Tsai-Wu index undefined");
  return max_over_plies(u, [](const PlyPointState& st) { return *st.tsai_wu; });
}

double PlateModel::max_over_plies(const Eigen::VectorXd& u,
                                  const std::function<double(const PlyPointState&)>& index) const {
  if (u.size() != num_dofs()) throw std::invalid_argument("displacement vector has the wrong size");
  double worst = -INFINITY;
  const auto& mesh = geometry_->mesh;
  // The plies' matrices once for every point (ply_matrices.hpp), and one buffer for the states.
  const std::vector<double> fractions = layup_.fractions();
  const std::vector<PlyMatrices> plies = ply_matrices(material_, layup_);
  std::vector<PlyPointState> states;
  for (std::size_t e = 0; e < mesh.elements.size(); ++e)
    for (const auto& g : geometry_->elements[e].full) {
      const auto strains = strains_from(mesh, static_cast<int>(e), g, u);
      ply_states(material_, fractions, plies, g.h, strains, states);
      for (const auto& st : states) worst = std::max(worst, index(st));
    }
  return worst;
}

}  // namespace fem
