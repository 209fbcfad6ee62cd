// One rule for success: conmin::Summary::success() is true only when the first-order check of the
// final point (check_final_point) finds a KKT point within tolerance, the feasibility tolerance
// being the run's own CTMIN. CONMIN's own answers on the manual's examples end with a constraint
// inside CTMIN (0 < g <= CTMIN): CONMIN calls them satisfied, and so must the verdict.
#include <gtest/gtest.h>

#include <conmin/conmin.hpp>
#include <string>

#include "legacy_case.hpp"
#include "reference_problems.hpp"

namespace {

using conmin_test::load_legacy_case;
using conmin_test::reference_problem;

conmin::Summary checked_run(const char* legacy_case, const char* problem) {
  const auto lc = load_legacy_case(legacy_case, false);
  auto rp = conmin_test::reference_problem_of(lc, problem);
  conmin::MinimizeSettings s;
  s.options = lc.options;
  s.record_calls = true;
  s.check_final_point = true;
  return conmin::minimize(rp.problem, rp.x0, s);
}

// The manual's examples 1 and 3 (reference/conmin-legacy): CONMIN's answers are feasible within
// its CTMIN = 0.004, not "infeasible", and the check adds no request to the call trace.
TEST(CheckFinalPoint, ManualRosenSuzukiIsFeasibleWithinCtmin) {
  const auto s = checked_run("manual_ex1_rosen_suzuki_fd", "rosen_suzuki");
  EXPECT_NE(s.verdict.kind, conmin::VerdictKind::infeasible) << s.verdict.text;
  EXPECT_EQ(s.verdict.text.find("infeasible"), std::string::npos) << s.verdict.text;
  const auto lc = load_legacy_case("manual_ex1_rosen_suzuki_fd", false);
  EXPECT_EQ(s.calls.size(), lc.calls.size());
}

TEST(CheckFinalPoint, ManualThreeBarTrussIsFeasibleWithinCtmin) {
  const auto s = checked_run("manual_ex3_three_bar_truss", "three_bar_truss");
  EXPECT_NE(s.verdict.kind, conmin::VerdictKind::infeasible) << s.verdict.text;
}

// Rosenbrock by finite differences from (-1.2, 1) (reference/conmin-legacy/unc_rosenbrock2d_fd):
// CONMIN stops on its objective-change test far from (1, 1); the check says so and success() is
// false, with the stop in the same words as propopt conmin ("stopped because ...").
TEST(CheckFinalPoint, RosenbrockByDifferencesIsNoSuccess) {
  const auto s = checked_run("unc_rosenbrock2d_fd", "rosenbrock2d");
  EXPECT_FALSE(s.success()) << s.verdict.text;
  EXPECT_EQ(conmin::stop_sentence(s, s.verdict.kind).rfind("stopped because", 0), 0u);
}

// Without the check nothing is claimed: not_checked, no success.
TEST(CheckFinalPoint, UncheckedRunIsNoSuccess) {
  const auto lc = load_legacy_case("hs35_fd", false);
  auto rp = reference_problem("hs35");
  rp.problem.lower = lc.setup.lower;
  rp.problem.upper = lc.setup.upper;
  conmin::MinimizeSettings s;
  s.options = lc.options;
  const auto sum = conmin::minimize(rp.problem, rp.x0, s);
  EXPECT_EQ(sum.verdict.kind, conmin::VerdictKind::not_checked);
  EXPECT_FALSE(sum.success());
}

}  // namespace
