// The printed report against the legacy text: legacy-output.txt (IPRINT = 5) of every public
// case and both builds, and the manual examples' legacy-output-manual-iprint<k>.txt. Lines are
// compared exactly; the only documented difference (reference/ASSUMPTIONS.md, CONMIN port) is
// the NFEASCT line of an unconstrained run, which depends on an uninitialised Fortran local.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "legacy_case.hpp"

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    out.push_back(line);
  }
  while (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

struct ReportCase {
  std::string name;
  bool r8;
  int iprint;
  std::string file;
};

class LegacyReport : public ::testing::TestWithParam<ReportCase> {};

TEST_P(LegacyReport, MatchesLegacyTextLineByLine) {
  const auto& p = GetParam();
  const auto lc = conmin_test::load_legacy_case(p.name, p.r8);
  std::ostringstream report;
  const auto res = conmin_test::replay(lc, 1e-10, &report, p.iprint);
  ASSERT_EQ(res.first_mismatch, "");
  const auto expected = lines_of(conmin_test::read_case_file(p.name, p.file));
  const auto actual = lines_of(report.str());
  std::size_t differences = 0;
  for (std::size_t i = 0; i < std::max(expected.size(), actual.size()); ++i) {
    const std::string e = i < expected.size() ? expected[i] : "<missing>";
    const std::string a = i < actual.size() ? actual[i] : "<missing>";
    if (e != a && ++differences <= 5)
      ADD_FAILURE() << p.file << " line " << i + 1 << "\n  legacy: " << e << "\n  port:   " << a;
  }
  EXPECT_EQ(differences, 0u);
  EXPECT_EQ(actual.size(), expected.size());
}

std::vector<ReportCase> report_cases() {
  std::vector<ReportCase> out;
  for (const char* name :
       {"hs21_analytic", "hs21_fd", "hs35_analytic", "hs35_fd", "manual_ex1_rosen_suzuki_fd",
        "manual_ex2_rosen_suzuki_analytic", "manual_ex3_three_bar_truss", "tp37",
        "unc_extrosen10_analytic", "unc_extrosen10_fd", "unc_quad5_analytic", "unc_quad5_fd",
        "unc_rosenbrock2d_analytic", "unc_rosenbrock2d_fd"}) {
    out.push_back({name, false, 5, "legacy-output.txt"});
    out.push_back({name, true, 5, "legacy-output.r8.txt"});
  }
  out.push_back({"manual_ex1_rosen_suzuki_fd", false, 2, "legacy-output-manual-iprint2.txt"});
  out.push_back({"manual_ex2_rosen_suzuki_analytic", false, 1, "legacy-output-manual-iprint1.txt"});
  out.push_back({"manual_ex3_three_bar_truss", false, 1, "legacy-output-manual-iprint1.txt"});
  return out;
}

INSTANTIATE_TEST_SUITE_P(PublicCases, LegacyReport, ::testing::ValuesIn(report_cases()),
                         [](const ::testing::TestParamInfo<ReportCase>& param_info) {
                           const auto& c = param_info.param;
                           return c.name + (c.r8 ? "_r8" : "_legacy") + "_iprint" +
                                  std::to_string(c.iprint);
                         });

}  // namespace
