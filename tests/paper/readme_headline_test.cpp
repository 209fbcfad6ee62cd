// The README's headline table (README.md, "What the tables are and how close we are") against what
// `propopt reproduce` writes: every variant column of it (angles / % change, and the label marks
// "(n.b.)", "(flat)") must be report.md's "Summary" row for the same table and objective, and the
// "scored within tolerance" row report.md's "Variants ranked" scores. The variants are computed
// alone (`--variants proxy,calibrated,figure5_band`: each variant's numbers are the bits of running
// it alone, reproduce.hpp), without the figures, the Figs. 5-7 sweep and the constrained study.
//
// GCC 12 at -O2 with the sanitizers (the CI's second build) reports -Wmaybe-uninitialized inside
// libstdc++'s std::function as <regex> instantiates it: a false positive in the library's code,
// silenced for this file only (as in tests/studies/sweep_figures_test.cpp).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace {

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line.substr(1));
  while (std::getline(in, cell, '|')) {
    const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  return out;
}

std::string strip_parentheses(const std::string& angles) {
  return angles.size() >= 2 && angles.front() == '(' ? angles.substr(1, angles.size() - 2) : angles;
}

const std::vector<std::string> kVariants{"proxy", "calibrated", "figure5_band"};

TEST(ReadmeHeadline, TableIsWhatReproduceWrites) {
  legacy::TempDir dir("readme_headline");
  const auto run = legacy::run_propopt("reproduce --variants proxy,calibrated,figure5_band --no-figures --no-sweep "
                                       "--no-constrained --quiet --out " + legacy::quoted(dir / "results"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string report = read_text(dir / "results" / "report.md");
  // report.md's Summary rows: | table | objective | paper angles | paper % | (angles) | % | ... |
  std::map<std::string, std::vector<std::string>> ours;  // "1, max C_T" -> "angles / %" per variant
  std::istringstream lines(report);
  for (std::string line; std::getline(lines, line);) {
    if (!std::regex_search(line, std::regex(R"(^\| [123] \| (max|min) )"))) continue;
    const auto c = cells(line);
    if (c.size() < 4 + 2 * kVariants.size()) continue;
    std::vector<std::string> v;
    for (std::size_t k = 0; k < kVariants.size(); ++k) v.push_back(strip_parentheses(c[4 + 2 * k]) + " / " + c[5 + 2 * k]);
    ours.emplace(c[0] + ", " + c[1], v);  // the first Summary row of a key (later tables share the shape)
  }
  ASSERT_EQ(ours.size(), 9u) << report;
  const std::string readme = read_text(std::filesystem::path(PROPOPT_SOURCE_DIR) / "README.md");
  std::istringstream rl(readme);
  int compared = 0;
  for (std::string line; std::getline(rl, line);) {
    if (!std::regex_search(line, std::regex(R"(^\| [123], (max|min) )"))) continue;
    const auto c = cells(line);
    ASSERT_GE(c.size(), 6u) << line;
    const auto& row = ours.at(c[0]);
    for (std::size_t k = 0; k < kVariants.size(); ++k)
      EXPECT_EQ(c[3 + k], row[k]) << "README row \"" << c[0] << "\", variant " << kVariants[k];
    ++compared;
  }
  EXPECT_EQ(compared, 9);
  // The scores: README "| scored within tolerance | | | 4 of 27 | ..." against "| rank | `v` | ... | w / t |".
  std::smatch m;
  ASSERT_TRUE(std::regex_search(readme, m, std::regex(R"(\| scored within tolerance \| \| \|([^\n]*))")));
  const auto scored = cells("|" + m[1].str());
  for (std::size_t k = 0; k < kVariants.size(); ++k) {
    std::smatch s;
    ASSERT_TRUE(std::regex_search(report, s, std::regex("\\| `" + kVariants[k] + "` \\|[^\\n]*\\| (\\d+) / (\\d+) \\|\\n")))
        << kVariants[k];
    EXPECT_EQ(scored.at(k), s[1].str() + " of " + s[2].str()) << kVariants[k];
  }
}

}  // namespace
