// The FSDT plate finite element model: assemble K of 9-node quadrilaterals (selective reduced
// integration by default), apply the supports, factor K once, and back-substitute for many loads.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "fem/laminate.hpp"
#include "fem/mesh.hpp"

namespace fem {

// K is singular or indefinite (missing support, zero thickness) or contains NaN.
struct SingularStiffness : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Boundary {
  clamped_root,          // edge x = x_min: u = v = w = phi_x = phi_y = 0
  simply_supported_ss1,  // all four edges w = 0; x-edges v = phi_y = 0, y-edges u = phi_x = 0
  simply_supported_ss2,  // all four edges w = 0; x-edges u = phi_y = 0, y-edges v = phi_x = 0
  none,                  // no support: K is singular (used to test the singularity check)
};

// Where a solve is, for the application's progress display and stop check (fem itself has none).
enum class SolvePhase {
  assembly,         // done/total: elements assembled
  factorization,    // 0/1 before the Cholesky factorization of K (one uninterruptible call), 1/1 after
  solution,         // 0/1 before the back-substitutions, 1/1 after
  eigen_iteration,  // done: operator applications of the Lanczos iteration (total 0: not known)
};
// Called by PlateModel and natural_modes between their phases and once an element (assembly) or
// an iteration (Lanczos). It may throw (the application's stop on a signal): the solve then
// unwinds, nothing half-made escapes. It only observes: no number depends on it. A model's
// solve() is thread-safe, so the monitor may be called from several threads at once.
using SolveMonitor = std::function<void(SolvePhase phase, long done, long total)>;

struct PlateSettings {
  enum class ShearIntegration { selective, full } shear_integration = ShearIntegration::selective;
  double shear_correction = 5.0 / 6.0;
  // banded_condensed: the banded solver after static condensation of each element's centre node
  // (interior_condensation.hpp): the same system exactly, fewer equations and a narrower band,
  // answers equal to banded_lapack's up to round-off (not bit for bit).
  enum class Solver { banded_lapack, sparse_cholesky, banded_condensed } solver = Solver::banded_lapack;
  bool zero_bending_twisting_coupling = false;  // D16 = D26 = 0 (mechanism study)
  // In-plane prestress resultant N_x(x, y) (N/m, tension positive), e.g. centrifugal stiffening;
  // adds the geometric stiffness integral N_x w,x dw,x dA (3x3 Gauss). Empty = none.
  std::function<double(double x, double y)> prestress_nx;
  SolveMonitor monitor;  // empty: no calls
};

// DOF components of a node; the full vectors index DOF 5*node + component.
enum Dof : int { kU = 0, kV = 1, kW = 2, kPhiX = 3, kPhiY = 4 };
constexpr int kDofPerNode = 5;
inline int dof_index(int node, int component) { return kDofPerNode * node + component; }

// Straight edges of the mesh's bounding box (for line loads).
enum class Edge { x_min, x_max, y_min, y_max };

struct MeshGeometry;    // shape functions and Jacobians at the Gauss points (mesh-only work)
class Factorization;    // the factored reduced K (banded LAPACK or Eigen sparse)
struct CondensedInterior;  // one element's condensed centre node (Solver::banded_condensed)

class PlateModel {
 public:
  PlateModel(Mesh mesh, Material material, Layup layup, Boundary boundary,
             PlateSettings settings = {});
  ~PlateModel();
  PlateModel(PlateModel&&) noexcept;
  PlateModel& operator=(PlateModel&&) noexcept;

  int num_nodes() const;
  int num_dofs() const { return kDofPerNode * num_nodes(); }
  int num_equations() const;  // free DOF (banded_condensed: without the element centre nodes)
  int bandwidth() const;      // half-bandwidth of the reduced K in equations (banded solver)
  const Mesh& mesh() const;
  Boundary boundary() const { return boundary_; }

  Eigen::VectorXd zero_load() const;
  // Consistent nodal forces of a transverse pressure q(x, y) (Pa, toward +z), 3x3 Gauss.
  Eigen::VectorXd pressure_load(const std::function<double(double x, double y)>& q) const;
  // Consistent nodal forces of a transverse line load f(x, y) (N/m, toward +z) along an edge.
  Eigen::VectorXd line_load(Edge edge, const std::function<double(double x, double y)>& f) const;
  // A total force F (N, +z) spread uniformly along the edge x = x_max (the tip).
  Eigen::VectorXd tip_line_load(double total_force) const;

  // Back-substitution only; the full displacement vector with zeros at constrained DOF.
  // Thread-safe: concurrent calls on one model share no mutable state.
  // Throws std::invalid_argument for a wrong size or a non-finite load.
  Eigen::VectorXd solve(const Eigen::VectorXd& full_load) const;
  Eigen::MatrixXd solve(const Eigen::MatrixXd& full_loads) const;  // one column a load case

  // Field values of a solution at a point (x, y) inside the mesh (throws std::out_of_range if not).
  Eigen::Matrix<double, 5, 1> displacement_at(const Eigen::VectorXd& u, double x, double y) const;
  double w_at(const Eigen::VectorXd& u, double x, double y) const;
  GeneralizedStrains strains_at(const Eigen::VectorXd& u, double x, double y) const;
  double thickness_at(double x, double y) const;
  // Ply strains, stresses and failure indices at (x, y), every ply's bottom and top face.
  std::vector<PlyPointState> ply_states_at(const Eigen::VectorXd& u, double x, double y) const;
  // Largest Tsai-Wu index over the Gauss points of every element (needs material strengths).
  double max_tsai_wu(const Eigen::VectorXd& u) const;
  // Largest value of index(state) over every ply's bottom and top face at the 3x3 Gauss points of
  // every element (e.g. a failure criterion of the ply stresses).
  double max_over_plies(const Eigen::VectorXd& u, const std::function<double(const PlyPointState&)>& index) const;

  const Material& material() const { return material_; }
  const Layup& layup() const { return layup_; }
  const PlateSettings& settings() const { return settings_; }

 private:
  friend class PlateAssembler;
  PlateModel(std::shared_ptr<const MeshGeometry> geometry, Material material, Layup layup,
             Boundary boundary, PlateSettings settings);
  void assemble_and_factor();

  std::shared_ptr<const MeshGeometry> geometry_;
  Material material_;
  Layup layup_;
  Boundary boundary_;
  PlateSettings settings_;
  std::vector<int> equation_of_dof_;  // -1 for a constrained (or condensed centre-node) DOF
  int num_equations_ = 0;
  int bandwidth_ = 0;
  std::unique_ptr<Factorization> factorization_;
  std::vector<CondensedInterior> interiors_;  // one an element with banded_condensed, else empty
};

// Mesh-only work (shape functions, Jacobians, thickness at Gauss points, connectivity) done once;
// model() then only evaluates the laminate, assembles and factors K: the optimizer builds
// hundreds of models on one mesh.
class PlateAssembler {
 public:
  explicit PlateAssembler(Mesh mesh);
  PlateModel model(const Material& material, const Layup& layup, Boundary boundary,
                   PlateSettings settings = {}) const;
  const Mesh& mesh() const;

  // Consistent nodal loads need only the mesh: the same vectors as PlateModel's functions of the
  // same names (bit for bit), without assembling or factoring a stiffness.
  Eigen::VectorXd pressure_load(const std::function<double(double x, double y)>& q) const;
  Eigen::VectorXd line_load(Edge edge, const std::function<double(double x, double y)>& f) const;
  Eigen::VectorXd tip_line_load(double total_force) const;

 private:
  std::shared_ptr<const MeshGeometry> geometry_;
};

}  // namespace fem
