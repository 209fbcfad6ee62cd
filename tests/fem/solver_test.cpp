// Solvers and conventions: banded LAPACK and sparse Cholesky agree to round-off, one factorization
// serves many loads, singular K is reported, results do not depend on the node or element-node
// order (ply angles are measured from the global x axis), and the clamped root fixes all DOF.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "fem/element.hpp"
#include "fem_test_support.hpp"

namespace {

const fem::Layup& kCoupled = fem_test::kCoupledStripLayup;
using fem_test::tapered_strip;

TEST(Solvers, BandedAndSparseCholeskyAgree) {
  fem::PlateSettings sparse;
  sparse.solver = fem::PlateSettings::Solver::sparse_cholesky;
  const fem::PlateModel a(tapered_strip(), fem_test::carbon_epoxy(), kCoupled, fem::Boundary::clamped_root);
  const fem::PlateModel b(tapered_strip(), fem_test::carbon_epoxy(), kCoupled, fem::Boundary::clamped_root, sparse);
  const auto f = a.pressure_load([](double x, double y) { return 100.0 * (1 + x) * (1 + 5 * y); });
  const auto ua = a.solve(f), ub = b.solve(f);
  // Round-off amplified by the condition number of K (membrane against bending stiffness of a
  // thin strip): 1.07e-10 measured with OpenBLAS's SkylakeX kernels, so 1e-9 and not 1e-10.
  EXPECT_LT((ua - ub).norm(), 1e-9 * ua.norm());
  EXPECT_GT(ua.norm(), 0.0);
}

TEST(Solvers, OneFactorizationManyRightHandSides) {
  const fem::PlateModel model(tapered_strip(), fem_test::carbon_epoxy(), kCoupled, fem::Boundary::clamped_root);
  Eigen::MatrixXd F(model.num_dofs(), 3);
  F.col(0) = model.tip_line_load(1.0);
  F.col(1) = model.pressure_load([](double, double) { return 10.0; });
  F.col(2) = 2.0 * F.col(0) - F.col(1);
  const Eigen::MatrixXd U = model.solve(F);
  for (int k = 0; k < 3; ++k) EXPECT_LT((U.col(k) - model.solve(Eigen::VectorXd(F.col(k)))).norm(), 1e-12 * U.norm());
  EXPECT_LT((U.col(2) - (2.0 * U.col(0) - U.col(1))).norm(), 1e-10 * U.norm());
}

TEST(Solvers, ClampedRootFixesEveryDofAlongTheRoot) {
  const auto mesh = tapered_strip();
  const fem::PlateModel model(mesh, fem_test::carbon_epoxy(), kCoupled, fem::Boundary::clamped_root);
  const auto u = model.solve(model.tip_line_load(1.0));
  for (int j = 0; j <= 2 * mesh.chord_elements; ++j)
    EXPECT_EQ(u.segment<5>(5 * mesh.node_at(0, j)).norm(), 0.0);
  EXPECT_EQ(model.num_equations(), model.num_dofs() - 5 * (2 * mesh.chord_elements + 1));
}

TEST(Solvers, MissingSupportIsReported) {
  for (auto solver : {fem::PlateSettings::Solver::banded_lapack, fem::PlateSettings::Solver::sparse_cholesky,
                      fem::PlateSettings::Solver::banded_condensed}) {
    fem::PlateSettings s;
    s.solver = solver;
    EXPECT_THROW(fem::PlateModel(tapered_strip(), fem_test::carbon_epoxy(), kCoupled, fem::Boundary::none, s), fem::SingularStiffness);
  }
}

TEST(Solvers, ZeroThicknessIsReported) {
  auto mesh = tapered_strip();
  mesh.set_uniform_thickness(0.0);
  for (auto solver : {fem::PlateSettings::Solver::banded_lapack, fem::PlateSettings::Solver::sparse_cholesky,
                      fem::PlateSettings::Solver::banded_condensed}) {
    fem::PlateSettings s;
    s.solver = solver;
    EXPECT_THROW(fem::PlateModel(mesh, fem_test::carbon_epoxy(), kCoupled, fem::Boundary::clamped_root, s), fem::SingularStiffness);
  }
}

TEST(Solvers, BadLoadVectorIsRejected) {
  const fem::PlateModel model(tapered_strip(), fem_test::carbon_epoxy(), kCoupled, fem::Boundary::clamped_root);
  EXPECT_THROW(model.solve(Eigen::VectorXd(Eigen::VectorXd::Zero(7))), std::invalid_argument);
  Eigen::VectorXd f = model.zero_load();
  f(100) = std::nan("");
  EXPECT_THROW(model.solve(f), std::invalid_argument);
}

// Node order: a random renumbering of the nodes and, separately, element connectivity that
// starts at another corner (the element's xi axis along global y) give the same field.
TEST(Conventions, NodeAndElementOrderDoNotChangeTheAnswer) {
  const auto mesh = tapered_strip();
  const fem::PlateModel reference(mesh, fem_test::carbon_epoxy(), kCoupled, fem::Boundary::clamped_root);
  const auto u_ref = reference.solve(reference.tip_line_load(1.0));

  std::vector<int> order(static_cast<std::size_t>(mesh.num_nodes()));
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(42);
  std::shuffle(order.begin(), order.end(), rng);
  auto rotated = fem::renumbered(mesh, order);
  for (auto& e : rotated.elements) {  // corners 0123 -> 1230, mid-sides 4567 -> 5674
    const auto old = e;
    for (int k = 0; k < 4; ++k) {
      e[static_cast<std::size_t>(k)] = old[static_cast<std::size_t>((k + 1) % 4)];
      e[static_cast<std::size_t>(4 + k)] = old[static_cast<std::size_t>(4 + (k + 1) % 4)];
    }
  }
  for (auto solver : {fem::PlateSettings::Solver::banded_lapack, fem::PlateSettings::Solver::sparse_cholesky,
                      fem::PlateSettings::Solver::banded_condensed}) {
    fem::PlateSettings s;
    s.solver = solver;
    const fem::PlateModel other(rotated, fem_test::carbon_epoxy(), kCoupled, fem::Boundary::clamped_root, s);
    const auto u = other.solve(other.tip_line_load(1.0));
    for (double y : {0.0, 0.05, 0.1}) EXPECT_NEAR(other.w_at(u, 1.0, y), reference.w_at(u_ref, 1.0, y), 1e-8 * std::abs(reference.w_at(u_ref, 1.0, 0.05)));
    const double twist = (other.w_at(u, 1.0, 0.1) - other.w_at(u, 1.0, 0.0)) / 0.1;
    const double twist_ref = (reference.w_at(u_ref, 1.0, 0.1) - reference.w_at(u_ref, 1.0, 0.0)) / 0.1;
    EXPECT_NEAR(twist, twist_ref, 1e-8 * std::abs(twist_ref));
    EXPECT_NE(twist_ref, 0.0);
  }
}

// Consistent pressure load: the nodal forces of a uniform q sum to q times the area.
TEST(Conventions, PressureLoadSumsToTheResultant) {
  const fem::PlateModel model(tapered_strip(), fem_test::carbon_epoxy(), kCoupled, fem::Boundary::clamped_root);
  EXPECT_NEAR(model.pressure_load([](double, double) { return 7.0; }).sum(), 7.0 * 0.1, 1e-12);
}

// The assembler shares the mesh work: a model from it equals one built directly.
TEST(Conventions, AssemblerModelEqualsDirectModel) {
  const fem::PlateAssembler assembler(tapered_strip());
  const auto a = assembler.model(fem_test::carbon_epoxy(), kCoupled, fem::Boundary::clamped_root);
  const fem::PlateModel b(tapered_strip(), fem_test::carbon_epoxy(), kCoupled, fem::Boundary::clamped_root);
  const auto f = a.tip_line_load(1.0);
  EXPECT_EQ((a.solve(f) - b.solve(f)).norm(), 0.0);
}

}  // namespace
