// Natural modes of the supported plate: assemble the reduced K and consistent M, solve
// K phi = omega^2 M phi for the lowest modes, normalise and classify them.
#include "fem/modal.hpp"
#include "propopt/common/number_text.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCore>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "element_matrix.hpp"
#include "factorization.hpp"
#include "mass_matrix.hpp"
#include "mesh_geometry.hpp"
#include "supports.hpp"

namespace fem {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Lower triangles of K and M on the free DOF (equation numbering in DOF order).
struct ReducedSystem {
  std::vector<int> equation_of_dof;  // -1 for a supported DOF
  int n = 0;
  SparseMatrix K, M;
};

ReducedSystem assemble(const MeshGeometry& geometry, const Material& material, const Layup& layup,
                       const PlyDensities& density, Boundary boundary, const PlateSettings& settings) {
  ReducedSystem s;
  FreeDofNumbering numbering = number_free_dofs(constrained_mask(geometry, boundary));
  s.equation_of_dof = std::move(numbering.equation_of_dof);
  s.n = numbering.count;
  if (s.n == 0) throw std::invalid_argument("every DOF is constrained: no free vibration");

  const auto laminate = element_laminate(material, layup, settings);
  const auto inertia = unit_inertia(layup, density);
  std::vector<Eigen::Triplet<double>> mass_lower;
  const std::size_t n_el = geometry.mesh.elements.size();
  std::vector<Eigen::Triplet<double>> stiffness_lower;
  stiffness_lower.reserve(n_el * 45 * 23);
  mass_lower.reserve(n_el * 45 * 23);
  ElementMatrix Ke, Me;
  const auto total = static_cast<long>(n_el);
  if (settings.monitor) settings.monitor(SolvePhase::assembly, 0, total);
  for (std::size_t e = 0; e < n_el; ++e) {
    element_matrix(geometry.elements[e], laminate, settings.shear_integration, Ke);
    if (settings.prestress_nx) add_prestress_stiffness(geometry.elements[e], settings.prestress_nx, Ke);
    element_mass_matrix(geometry.elements[e], inertia, Me);
    const std::array<int, 45> eq = element_equations(geometry.mesh, e, s.equation_of_dof);
    for (int q = 0; q < 45; ++q) {
      const int j = eq[static_cast<std::size_t>(q)];
      if (j < 0) continue;
      for (int p = 0; p < 45; ++p) {
        const int i = eq[static_cast<std::size_t>(p)];
        if (i < j) continue;
        stiffness_lower.emplace_back(i, j, Ke(p, q));
        mass_lower.emplace_back(i, j, Me(p, q));
      }
    }
    if (settings.monitor) settings.monitor(SolvePhase::assembly, static_cast<long>(e) + 1, total);
  }
  s.K.resize(s.n, s.n);
  s.K.setFromTriplets(stiffness_lower.begin(), stiffness_lower.end());
  s.M.resize(s.n, s.n);
  s.M.setFromTriplets(mass_lower.begin(), mass_lower.end());
  return s;
}

// (K - sigma M)^-1 x for Spectra's shift-and-invert mode, with sigma = 0: the sparse Cholesky
// factor of K (factorization.hpp), which also detects a mechanism.
class StiffnessInverse {
 public:
  using Scalar = double;
  StiffnessInverse(int n, const Factorization& factor, const SolveMonitor& monitor)
      : n_(n), factor_(factor), monitor_(monitor), work_(n, 1) {}
  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }
  void set_shift(double sigma) {
    if (sigma != 0.0) throw std::logic_error("StiffnessInverse: only the shift 0 is factored");
  }
  // One application a Lanczos step: the iteration's check point (the monitor may throw to stop it).
  void perform_op(const double* x_in, double* y_out) const {
    if (monitor_) monitor_(SolvePhase::eigen_iteration, ++applications_, 0);
    work_.col(0) = Eigen::Map<const Eigen::VectorXd>(x_in, n_);
    factor_.solve_in_place(work_);
    Eigen::Map<Eigen::VectorXd>(y_out, n_) = work_.col(0);
  }

 private:
  Eigen::Index n_;
  const Factorization& factor_;
  const SolveMonitor& monitor_;
  mutable long applications_ = 0;
  mutable Eigen::MatrixXd work_;
};

struct EigenPairs {
  Eigen::VectorXd omega2;   // ascending
  Eigen::MatrixXd vectors;  // reduced numbering, one column a mode
};

// Below this many free DOF the dense solver is cheap and always succeeds.
constexpr int kDenseLimit = 400;

EigenPairs dense_modes(const ReducedSystem& s, int modes) {
  const Eigen::MatrixXd K = Eigen::MatrixXd(s.K).selfadjointView<Eigen::Lower>();
  const Eigen::MatrixXd M = Eigen::MatrixXd(s.M).selfadjointView<Eigen::Lower>();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(K, M, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (solver.info() != Eigen::Success) throw ModalAnalysisError("dense generalized eigensolver failed (mass matrix not positive definite?)");
  return {solver.eigenvalues().head(modes), solver.eigenvectors().leftCols(modes)};
}

EigenPairs lanczos_modes(const ReducedSystem& s, const Factorization& factor, int modes, double tolerance,
                         const SolveMonitor& monitor) {
  StiffnessInverse op(s.n, factor, monitor);
  Spectra::SparseSymMatProd<double> mass(s.M);
  // Subspace: twice the wanted modes plus a margin, as ARPACK's guidance suggests.
  const int ncv = std::min(s.n, std::max(2 * modes + 1, modes + 20));
  Spectra::SymGEigsShiftSolver<StiffnessInverse, Spectra::SparseSymMatProd<double>, Spectra::GEigsMode::ShiftInvert>
      solver(op, mass, modes, ncv, 0.0);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, tolerance, Spectra::SortRule::SmallestAlge);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw ModalAnalysisError("Lanczos eigensolver did not converge for " + std::to_string(modes) + " modes");
  return {solver.eigenvalues(), solver.eigenvectors()};
}

// The full vector of a reduced mode, M-normalised and signed by its largest entry.
Eigen::VectorXd full_shape(const ReducedSystem& s, const Eigen::VectorXd& reduced) {
  const double norm2 = reduced.dot(s.M.selfadjointView<Eigen::Lower>() * reduced);
  if (!(norm2 > 0.0) || !std::isfinite(norm2)) throw ModalAnalysisError("mode shape has a zero or non-finite mass norm");
  Eigen::Index largest = 0;
  reduced.cwiseAbs().maxCoeff(&largest);
  const double scale = (reduced(largest) < 0.0 ? -1.0 : 1.0) / std::sqrt(norm2);
  Eigen::VectorXd full = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(s.equation_of_dof.size()));
  for (std::size_t k = 0; k < s.equation_of_dof.size(); ++k)
    if (const int q = s.equation_of_dof[k]; q >= 0) full(static_cast<Eigen::Index>(k)) = scale * reduced(q);
  return full;
}

}  // namespace

std::vector<NaturalMode> natural_modes(const Mesh& mesh, const Material& material, const Layup& layup,
                                       const PlyDensities& density, Boundary boundary,
                                       const PlateSettings& plate_settings, const ModalSettings& modal_settings) {
  material.validate();
  layup.validate();
  density.validate(layup);
  if (!(modal_settings.tolerance > 0.0 && modal_settings.tolerance < 1e-2))
    throw std::invalid_argument("modal tolerance must be in (0, 0.01)");
  const MeshGeometry geometry(mesh);
  const ReducedSystem s = assemble(geometry, material, layup, density, boundary, plate_settings);
  if (modal_settings.modes < 1 || modal_settings.modes > s.n)
    throw std::invalid_argument("modes must be in [1, " + std::to_string(s.n) + "] (the free DOF), got " +
                                std::to_string(modal_settings.modes));
  // Factor K first: a mechanism is reported as SingularStiffness whichever solver follows.
  const auto& monitor = plate_settings.monitor;
  if (monitor) monitor(SolvePhase::factorization, 0, 1);
  const auto factor = factor_sparse(s.K);
  if (monitor) monitor(SolvePhase::factorization, 1, 1);
  const bool few_dof = s.n <= kDenseLimit || 2 * modal_settings.modes + 1 >= s.n;
  if (modal_settings.solver == ModalSettings::Solver::lanczos && 2 * modal_settings.modes + 1 >= s.n)
    throw std::invalid_argument("the Lanczos solver needs more than 2 modes + 1 free DOF (" + std::to_string(s.n) + ")");
  const bool dense = modal_settings.solver == ModalSettings::Solver::dense ||
                     (modal_settings.solver == ModalSettings::Solver::automatic && few_dof);
  const EigenPairs pairs = dense ? dense_modes(s, modal_settings.modes)
                                 : lanczos_modes(s, *factor, modal_settings.modes, modal_settings.tolerance, monitor);
  std::vector<NaturalMode> modes;
  for (Eigen::Index k = 0; k < pairs.omega2.size(); ++k) {
    const double omega2 = pairs.omega2(k);
    if (!std::isfinite(omega2) || !(omega2 > 0.0))
      throw ModalAnalysisError("eigenvalue " + std::to_string(k + 1) + " is not a finite positive omega^2 (" +
                               propopt_common::shown_number(omega2) + ")");
    NaturalMode m;
    m.omega = std::sqrt(omega2);
    m.frequency_hz = m.omega / (2.0 * std::numbers::pi);
    m.shape = full_shape(s, pairs.vectors.col(k));
    m.classification = classify_mode(mesh, m.shape);
    modes.push_back(std::move(m));
  }
  return modes;
}

}  // namespace fem
