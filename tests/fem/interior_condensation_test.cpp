// Static condensation of the element centre nodes (PlateSettings::Solver::banded_condensed): the
// same linear system exactly eliminated, so the displacements (centre nodes included), strains
// and ply stresses equal the uncondensed banded solver's to round-off, with 5 fewer equations an
// element and a narrower band; a missing support and a zero thickness are still reported.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fem_test_support.hpp"

namespace {

using Solver = fem::PlateSettings::Solver;
const fem::Layup& kCoupled = fem_test::kCoupledStripLayup;
using fem_test::tapered_strip;

fem::PlateModel model(Solver solver, const fem::Mesh& mesh = tapered_strip(), fem::Boundary b = fem::Boundary::clamped_root) {
  fem::PlateSettings s;
  s.solver = solver;
  return fem::PlateModel(mesh, fem_test::carbon_epoxy(), kCoupled, b, s);
}

// A pressure that varies over every element loads the centre nodes too (their condensed loads
// and their recovery are then both exercised).
double varying_pressure(double x, double y) { return 100.0 * (1 + x) * (1 + 5 * y); }

TEST(InteriorCondensation, DisplacementsEqualTheBandedSolversToRoundOff) {
  const auto banded = model(Solver::banded_lapack);
  const auto condensed = model(Solver::banded_condensed);
  const auto f = banded.pressure_load(varying_pressure);
  const auto ub = banded.solve(f), uc = condensed.solve(f);
  ASSERT_GT(ub.norm(), 0.0);
  // The tolerance of Solvers.BandedAndSparseCholeskyAgree: the round-off of a thin strip's K.
  EXPECT_LT((ub - uc).norm(), 1e-9 * ub.norm());
  // The centre node of the first element (recovered, not solved for) in particular.
  const int centre = tapered_strip().elements.front()[8];
  EXPECT_LT((ub.segment<5>(5 * centre) - uc.segment<5>(5 * centre)).norm(), 1e-9 * ub.segment<5>(5 * centre).norm());
  EXPECT_GT(ub.segment<5>(5 * centre).norm(), 0.0);
}

TEST(InteriorCondensation, StrainsAndPlyStressesFollowTheDisplacements) {
  const auto banded = model(Solver::banded_lapack);
  const auto condensed = model(Solver::banded_condensed);
  const auto f = banded.pressure_load(varying_pressure);
  const auto ub = banded.solve(f), uc = condensed.solve(f);
  // Inside an element, where the centre node's shape function is largest.
  const auto eb = banded.strains_at(ub, 0.05, 0.0166), ec = condensed.strains_at(uc, 0.05, 0.0166);
  EXPECT_NEAR(ec.curvature(0), eb.curvature(0), 1e-8 * std::abs(eb.curvature(0)));
  EXPECT_NEAR(ec.curvature(2), eb.curvature(2), 1e-8 * std::abs(eb.curvature(0)));
  const double tb = banded.max_over_plies(ub, [](const fem::PlyPointState& p) { return std::abs(p.stress_12(0)); });
  const double tc = condensed.max_over_plies(uc, [](const fem::PlyPointState& p) { return std::abs(p.stress_12(0)); });
  EXPECT_NEAR(tc, tb, 1e-8 * tb);
}

TEST(InteriorCondensation, FiveFewerEquationsAnElementAndANarrowerBand) {
  const auto mesh = tapered_strip();
  const auto banded = model(Solver::banded_lapack, mesh);
  const auto condensed = model(Solver::banded_condensed, mesh);
  EXPECT_EQ(condensed.num_equations(), banded.num_equations() - 5 * static_cast<int>(mesh.elements.size()));
  EXPECT_LT(condensed.bandwidth(), banded.bandwidth());
}

TEST(InteriorCondensation, ManyLoadCasesAtOnceEqualOneAtATime) {
  const auto condensed = model(Solver::banded_condensed);
  Eigen::MatrixXd F(condensed.num_dofs(), 2);
  F.col(0) = condensed.tip_line_load(1.0);
  F.col(1) = condensed.pressure_load(varying_pressure);
  const Eigen::MatrixXd U = condensed.solve(F);
  for (int k = 0; k < 2; ++k)
    EXPECT_LT((U.col(k) - condensed.solve(Eigen::VectorXd(F.col(k)))).norm(), 1e-12 * U.norm());
}

TEST(InteriorCondensation, MissingSupportAndZeroThicknessAreReported) {
  EXPECT_THROW(model(Solver::banded_condensed, tapered_strip(), fem::Boundary::none), fem::SingularStiffness);
  auto flat = tapered_strip();
  flat.set_uniform_thickness(0.0);
  EXPECT_THROW(model(Solver::banded_condensed, flat), fem::SingularStiffness);
}

TEST(InteriorCondensation, ACentreNodeSharedByTwoElementsIsRefused) {
  // The first element listed twice (a valid mesh for the uncondensed solvers, which add both
  // stiffnesses): its centre node is no longer interior to one element.
  auto mesh = tapered_strip(2, 1);
  mesh.elements.push_back(mesh.elements.front());
  EXPECT_NO_THROW(model(Solver::banded_lapack, mesh));
  try {
    model(Solver::banded_condensed, mesh);
    FAIL() << "a shared centre node was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("centre node"), std::string::npos) << e.what();
  }
}

}  // namespace
