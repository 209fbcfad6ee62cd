// PlateModel: number the free DOF, assemble K into the solver's storage, factor it once, and
// back-substitute for each load.
#include "fem/plate_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "element_matrix.hpp"
#include "factorization.hpp"
#include "interior_condensation.hpp"
#include "mesh_geometry.hpp"
#include "supports.hpp"

namespace fem {
namespace {

void validate_settings(const PlateSettings& s) {
  if (!(s.shear_correction > 0.0) || !std::isfinite(s.shear_correction))
    throw std::invalid_argument("settings.shear_correction must be > 0");
}

// The constrained DOF, and with condensation also the centre-node DOF (eliminated element by
// element, so they get no equation of the assembled system).
std::vector<bool> dofs_without_equation(const MeshGeometry& geometry, Boundary boundary, bool condensed) {
  std::vector<bool> without = constrained_mask(geometry, boundary);
  if (!condensed) return without;
  const std::vector<bool> centre = centre_dof_mask(geometry.mesh);
  for (std::size_t k = 0; k < without.size(); ++k) {
    if (centre[k] && without[k])
      throw std::invalid_argument("solver banded_condensed: a centre-node DOF is constrained (DOF " +
                                  std::to_string(k) + "); use banded_lapack for this support");
    without[k] = without[k] || centre[k];
  }
  return without;
}

}  // namespace

PlateModel::PlateModel(Mesh mesh, Material material, Layup layup, Boundary boundary, PlateSettings settings)
    : PlateModel(std::make_shared<const MeshGeometry>(std::move(mesh)), std::move(material), std::move(layup),
                 boundary, settings) {}

PlateModel::PlateModel(std::shared_ptr<const MeshGeometry> geometry, Material material, Layup layup,
                       Boundary boundary, PlateSettings settings)
    : geometry_(std::move(geometry)), material_(std::move(material)), layup_(std::move(layup)),
      boundary_(boundary), settings_(settings) {
  material_.validate();
  layup_.validate();
  validate_settings(settings_);
  assemble_and_factor();
}

PlateModel::~PlateModel() = default;
PlateModel::PlateModel(PlateModel&&) noexcept = default;
PlateModel& PlateModel::operator=(PlateModel&&) noexcept = default;

int PlateModel::num_nodes() const { return geometry_->mesh.num_nodes(); }
const Mesh& PlateModel::mesh() const { return geometry_->mesh; }
int PlateModel::num_equations() const { return num_equations_; }
int PlateModel::bandwidth() const { return bandwidth_; }
Eigen::VectorXd PlateModel::zero_load() const { return Eigen::VectorXd::Zero(num_dofs()); }

void PlateModel::assemble_and_factor() {
  const Mesh& mesh = geometry_->mesh;
  const bool condensed = settings_.solver == PlateSettings::Solver::banded_condensed;
  FreeDofNumbering numbering = number_free_dofs(dofs_without_equation(*geometry_, boundary_, condensed));
  equation_of_dof_ = std::move(numbering.equation_of_dof);
  num_equations_ = numbering.count;
  if (num_equations_ == 0) throw std::invalid_argument("every DOF is constrained: nothing to solve");

  const int n_el = static_cast<int>(mesh.elements.size());
  std::vector<std::array<int, 45>> equations(static_cast<std::size_t>(n_el));
  bandwidth_ = 0;
  for (int e = 0; e < n_el; ++e) {
    equations[static_cast<std::size_t>(e)] = element_equations(mesh, static_cast<std::size_t>(e), equation_of_dof_);
    int lo = num_equations_, hi = -1;
    for (int q : equations[static_cast<std::size_t>(e)])
      if (q >= 0) { lo = std::min(lo, q); hi = std::max(hi, q); }
    if (hi >= 0) bandwidth_ = std::max(bandwidth_, hi - lo);
  }

  const auto laminate = element_laminate(material_, layup_, settings_);
  const auto& monitor = settings_.monitor;
  const auto assembled = [&](int e) {
    if (monitor) monitor(SolvePhase::assembly, e, n_el);
  };
  const auto factoring = [&](long done) {
    if (monitor) monitor(SolvePhase::factorization, done, 1);
  };
  ElementMatrix Ke;
  // Scatter the lower triangle of each element matrix into the sparse solver's triplets.
  auto for_each_entry = [&](auto&& add) {
    for (int e = 0; e < n_el; ++e) {
      element_matrix(geometry_->elements[static_cast<std::size_t>(e)], laminate, settings_.shear_integration, Ke);
      if (settings_.prestress_nx) add_prestress_stiffness(geometry_->elements[static_cast<std::size_t>(e)], settings_.prestress_nx, Ke);
      const auto& eq = equations[static_cast<std::size_t>(e)];
      for (int q = 0; q < 45; ++q) {
        const int j = eq[static_cast<std::size_t>(q)];
        if (j < 0) continue;
        for (int p = 0; p < 45; ++p) {
          const int i = eq[static_cast<std::size_t>(p)];
          if (i >= j) add(i, j, Ke(p, q));
        }
      }
      assembled(e + 1);
    }
  };
  assembled(0);  // before the band storage is zeroed: gigabytes under --allow-large take seconds
  interiors_.clear();
  if (settings_.solver != PlateSettings::Solver::sparse_cholesky) {
    BandMatrix K(num_equations_, bandwidth_, geometry_->band_storage);
    if (condensed) interiors_.reserve(static_cast<std::size_t>(n_el));
    // The same additions as for_each_entry (each K(i, j) receives the elements' entries in element
    // order, so the sums and their round-off are unchanged), with the column of K addressed once
    // per element column instead of once per entry.
    const auto ld = static_cast<std::ptrdiff_t>(bandwidth_) + 1;
    for (int e = 0; e < n_el; ++e) {
      element_matrix(geometry_->elements[static_cast<std::size_t>(e)], laminate, settings_.shear_integration, Ke);
      if (settings_.prestress_nx) add_prestress_stiffness(geometry_->elements[static_cast<std::size_t>(e)], settings_.prestress_nx, Ke);
      // Condensed: Ke's boundary block becomes K_c; the centre DOF have no equation (eq = -1).
      const auto& eq = equations[static_cast<std::size_t>(e)];
      if (condensed) interiors_.push_back(condense_interior(mesh, static_cast<std::size_t>(e), eq, Ke));
      for (int q = 0; q < 45; ++q) {
        const int j = eq[static_cast<std::size_t>(q)];
        if (j < 0) continue;
        double* column = K.ab.data() + static_cast<std::ptrdiff_t>(j) * ld - j;  // column[i] = K(i, j)
        const double* ke = Ke.data() + 45 * q;                                   // Ke(., q), column-major
        for (int p = 0; p < 45; ++p)
          if (const int i = eq[static_cast<std::size_t>(p)]; i >= j) column[i] += ke[p];
      }
      assembled(e + 1);
    }
    factoring(0);
    factorization_ = factor_banded(std::move(K));
    factoring(1);
  } else {
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(static_cast<std::size_t>(n_el) * 45 * 23);
    for_each_entry([&triplets](int i, int j, double v) { triplets.emplace_back(i, j, v); });
    factoring(0);
    factorization_ = factor_sparse(num_equations_, triplets);
    factoring(1);
  }
}

Eigen::MatrixXd PlateModel::solve(const Eigen::MatrixXd& full_loads) const {
  if (full_loads.rows() != num_dofs())
    throw std::invalid_argument("load vector must have 5 * num_nodes = " + std::to_string(num_dofs()) + " rows");
  if (!full_loads.allFinite()) throw std::invalid_argument("load vector contains NaN or infinity");
  Eigen::MatrixXd reduced(num_equations_, full_loads.cols());
  for (std::size_t k = 0; k < equation_of_dof_.size(); ++k)
    if (const int q = equation_of_dof_[k]; q >= 0) reduced.row(q) = full_loads.row(static_cast<Eigen::Index>(k));
  if (!interiors_.empty()) condense_loads(interiors_, full_loads, reduced);
  if (settings_.monitor) settings_.monitor(SolvePhase::solution, 0, 1);
  factorization_->solve_in_place(reduced);
  if (settings_.monitor) settings_.monitor(SolvePhase::solution, 1, 1);
  if (!reduced.allFinite()) throw SingularStiffness("solution contains NaN or infinity");
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(num_dofs(), full_loads.cols());
  for (std::size_t k = 0; k < equation_of_dof_.size(); ++k)
    if (const int q = equation_of_dof_[k]; q >= 0) u.row(static_cast<Eigen::Index>(k)) = reduced.row(q);
  if (!interiors_.empty()) {
    recover_interiors(interiors_, full_loads, u);
    if (!u.allFinite()) throw SingularStiffness("solution contains NaN or infinity");
  }
  return u;
}

Eigen::VectorXd PlateModel::solve(const Eigen::VectorXd& full_load) const {
  const Eigen::MatrixXd u = solve(Eigen::MatrixXd(full_load));
  return u.col(0);
}

PlateAssembler::PlateAssembler(Mesh mesh) : geometry_(std::make_shared<const MeshGeometry>(std::move(mesh))) {}

PlateModel PlateAssembler::model(const Material& material, const Layup& layup, Boundary boundary,
                                 PlateSettings settings) const {
  return PlateModel(geometry_, material, layup, boundary, settings);
}

const Mesh& PlateAssembler::mesh() const { return geometry_->mesh; }

}  // namespace fem
