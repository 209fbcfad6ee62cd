// The solve monitor (PlateSettings::monitor): the application's progress display and stop check
// sees the phases in order (assembly by elements, factorization, solution; Lanczos steps in the
// modal solve), a monitor that throws stops the solve there, and no number depends on it.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "fem/modal.hpp"
#include "fem_test_support.hpp"

namespace {

const fem::Layup& kCoupled = fem_test::kCoupledStripLayup;
using fem_test::tapered_strip;

struct Call {
  fem::SolvePhase phase;
  long done, total;
};

struct Stop : std::runtime_error {
  Stop() : std::runtime_error("stopped by the monitor") {}
};

}  // namespace

// 30 elements: assembly 0..30 of 30, factorization 0 then 1, solution 0 then 1; the same
// deflections to the bit as without a monitor, for both factorizations.
TEST(SolveMonitor, SeesEveryPhaseInOrderAndChangesNoNumber) {
  for (const auto solver : {fem::PlateSettings::Solver::banded_lapack, fem::PlateSettings::Solver::sparse_cholesky}) {
    fem::PlateSettings plain;
    plain.solver = solver;
    fem::PlateSettings watched = plain;
    std::vector<Call> calls;
    watched.monitor = [&calls](fem::SolvePhase p, long done, long total) { calls.push_back({p, done, total}); };
    const fem::PlateModel a(tapered_strip(), fem_test::carbon_epoxy(), kCoupled, fem::Boundary::clamped_root, plain);
    const fem::PlateModel b(tapered_strip(), fem_test::carbon_epoxy(), kCoupled, fem::Boundary::clamped_root, watched);
    const auto f = a.pressure_load([](double x, double y) { return 100.0 * (1 + x) * (1 + 5 * y); });
    const Eigen::VectorXd ua = a.solve(f), ub = b.solve(f);
    EXPECT_EQ(ua, ub);  // bit for bit

    ASSERT_EQ(calls.size(), 31u + 2u + 2u);
    for (long e = 0; e <= 30; ++e) {
      EXPECT_EQ(calls[static_cast<std::size_t>(e)].phase, fem::SolvePhase::assembly);
      EXPECT_EQ(calls[static_cast<std::size_t>(e)].done, e);
      EXPECT_EQ(calls[static_cast<std::size_t>(e)].total, 30);
    }
    EXPECT_EQ(calls[31].phase, fem::SolvePhase::factorization);
    EXPECT_EQ(calls[31].done, 0);
    EXPECT_EQ(calls[32].done, 1);
    EXPECT_EQ(calls[33].phase, fem::SolvePhase::solution);
    EXPECT_EQ(calls[34].done, 1);
  }
}

// The application stops a solve by throwing from the monitor (its signal check): the exception
// leaves the model's constructor in the assembly, before anything is factored.
TEST(SolveMonitor, AThrowingMonitorStopsTheAssembly) {
  fem::PlateSettings s;
  long factorizations = 0;
  s.monitor = [&factorizations](fem::SolvePhase p, long done, long) {
    if (p == fem::SolvePhase::factorization) ++factorizations;
    if (p == fem::SolvePhase::assembly && done == 7) throw Stop();
  };
  EXPECT_THROW(fem::PlateModel(tapered_strip(), fem_test::carbon_epoxy(), kCoupled, fem::Boundary::clamped_root, s), Stop);
  EXPECT_EQ(factorizations, 0);
}

// The Lanczos solve reports each operator application (a step of the iteration) and can be
// stopped at one; watched, it gives the same frequencies to the bit.
TEST(SolveMonitor, LanczosStepsAreCheckPoints) {
  auto mesh = fem::rectangle_mesh(0.5, 0.1, 10, 2);
  mesh.set_uniform_thickness(0.004);
  fem::ModalSettings lanczos;
  lanczos.modes = 4;
  lanczos.solver = fem::ModalSettings::Solver::lanczos;
  const auto material = fem_test::carbon_epoxy();
  const auto layup = fem_test::parse_layup("0/90/30/30/90/0");
  const auto density = fem::PlyDensities::uniform(1550.0);
  fem::PlateSettings watched;
  long steps = 0;
  watched.monitor = [&steps](fem::SolvePhase p, long done, long) {
    if (p == fem::SolvePhase::eigen_iteration) steps = done;
  };
  const auto a = fem::natural_modes(mesh, material, layup, density, fem::Boundary::clamped_root, {}, lanczos);
  const auto b = fem::natural_modes(mesh, material, layup, density, fem::Boundary::clamped_root, watched, lanczos);
  EXPECT_GT(steps, 4);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].omega, b[i].omega) << "mode " << i + 1;

  fem::PlateSettings stopping;
  stopping.monitor = [](fem::SolvePhase p, long done, long) {
    if (p == fem::SolvePhase::eigen_iteration && done == 3) throw Stop();
  };
  EXPECT_THROW(fem::natural_modes(mesh, material, layup, density, fem::Boundary::clamped_root, stopping, lanczos), Stop);
}
