// The port against the legacy Fortran call traces (reference/conmin-legacy/<case>/calls.csv and
// calls.r8.csv): every request, in order, at the same x to 1e-10 relative, and the same final
// design, for all 14 public cases in both constants modes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "legacy_case.hpp"

namespace {

using conmin_test::load_legacy_case;
using conmin_test::replay;

struct TraceCase {
  std::string name;
  bool r8;
};

class LegacyTrace : public ::testing::TestWithParam<TraceCase> {};

TEST_P(LegacyTrace, SameCallSequenceAndFinalDesign) {
  const auto& p = GetParam();
  const auto lc = load_legacy_case(p.name, p.r8);
  const auto res = replay(lc);
  EXPECT_EQ(res.first_mismatch, "") << p.name << (p.r8 ? " (r8)" : "");
  RecordProperty("worst_relative_x", std::to_string(res.worst_relative_x));
  std::printf("%s%s: %zu calls, worst relative x difference %.3g\n", p.name.c_str(),
              p.r8 ? " (r8)" : "", res.matched_calls, res.worst_relative_x);
  EXPECT_EQ(res.matched_calls, lc.calls.size());
  EXPECT_EQ(res.iterations, lc.iterations);
  EXPECT_EQ(res.termination, lc.termination);
  ASSERT_EQ(res.x.size(), lc.final_x.size());
  for (std::size_t i = 0; i < res.x.size(); ++i)
    EXPECT_NEAR(res.x[i], lc.final_x[i], 1e-10 * std::max(1.0, std::abs(lc.final_x[i])));
  EXPECT_NEAR(res.obj, lc.final_obj, 1e-10 * std::max(1.0, std::abs(lc.final_obj)));
  for (std::size_t j = 0; j < res.g.size(); ++j)
    EXPECT_NEAR(res.g[j], lc.final_g[j], 1e-10 * std::max(1.0, std::abs(lc.final_g[j])));
}

std::vector<TraceCase> all_cases() {
  std::vector<TraceCase> out;
  for (const char* name :
       {"hs21_analytic", "hs21_fd", "hs35_analytic", "hs35_fd", "manual_ex1_rosen_suzuki_fd",
        "manual_ex2_rosen_suzuki_analytic", "manual_ex3_three_bar_truss", "tp37",
        "unc_extrosen10_analytic", "unc_extrosen10_fd", "unc_quad5_analytic", "unc_quad5_fd",
        "unc_rosenbrock2d_analytic", "unc_rosenbrock2d_fd"})
    for (bool r8 : {false, true}) out.push_back({name, r8});
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllPublicCases, LegacyTrace, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<TraceCase>& param_info) {
                           return param_info.param.name + (param_info.param.r8 ? "_r8" : "_legacy");
                         });

// The constants setting matters: hs21_analytic needs 13 objective calls as written and 4 in the
// promoted build (reference/conmin-legacy/README.md), so replaying the as-written trace with
// double constants must diverge.
TEST(LegacyTraceConstants, Hs21AnalyticDivergesWithTheOtherConstants) {
  auto lc = load_legacy_case("hs21_analytic", false);
  lc.options.constants = conmin::Constants::double_literals;
  const auto res = replay(lc);
  EXPECT_NE(res.first_mismatch, "");
}

}  // namespace
