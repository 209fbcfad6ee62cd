// The legibility of Figs. 5-7 as `propopt sweep` and `propopt reproduce` draw them: the
// paper's Fig. 5 is C_T against theta, one curve per J (0.45, 0.5, 0.55), at beta75 = 15 deg only.
// Our sweep has both blade angles: each gets its own panel, each J's metal blade is a dashed line in
// that J's colour, no colour is yellow and the key is outside below the plot. The checks read the
// gnuplot scripts, which are written with or without gnuplot.
//
// GCC 12 at -O2 with the sanitizers (the CI's second build) reports -Wmaybe-uninitialized inside
// libstdc++'s std::function as <regex> instantiates it: a false positive in the library's code,
// silenced for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "propopt/plot/plot.hpp"
#include "propopt/studies/sweep/sweep.hpp"

namespace propopt {
namespace {

namespace fs = std::filesystem;

// A made-up sweep (no analysis): C_T = 0.04 + 0.01 cos(theta) for each J and beta75, metal 0.03 + J / 100.
SweepResult two_blade_angles() {
  SweepResult r;
  r.spec.theta_deg = {-90, -45, 0, 45, 90};
  r.spec.J = {0.45, 0.5, 0.55};
  r.spec.beta75_deg = {15, 25};
  for (double b : r.spec.beta75_deg)
    for (double j : r.spec.J)
      for (double t : r.spec.theta_deg) {
        SweepRow row{t, j, b, true, {}, {}, {}};
        row.composite.CT = 0.04 + 0.01 * std::cos(t * M_PI / 180) + b / 1000;
        row.metal.CT = 0.03 + j / 100 + b / 1000;
        r.rows.push_back(row);
      }
  return r;
}

std::string read(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The plot command lines of one panel (from its "set title" to the next).
std::vector<std::string> panels(const std::string& gp) {
  std::vector<std::string> out;
  std::size_t at = gp.find("set title ");
  while (at != std::string::npos) {
    const std::size_t next = gp.find("set title ", at + 1);
    out.push_back(gp.substr(at, next == std::string::npos ? std::string::npos : next - at));
    at = next;
  }
  return out;
}

class SweepFigures : public ::testing::Test {
 protected:
  void SetUp() override {
    // one folder per test: CTest runs the tests in parallel
    dir = fs::temp_directory_path() /
          (std::string("propopt_sweep_figures_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    write_sweep_outputs(two_blade_angles(), dir);
    gp = read(dir / "fig5_CT.gp");
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
  std::string gp;
};

TEST_F(SweepFigures, Fig5PutsEachBladeAngleInItsOwnPanel) {
  EXPECT_NE(gp.find("set multiplot layout 1,2"), std::string::npos) << gp;
  const auto p = panels(gp);
  ASSERT_EQ(p.size(), 2u) << gp;
  EXPECT_NE(p[0].find("beta75 = 15 deg"), std::string::npos) << p[0];
  EXPECT_NE(p[1].find("beta75 = 25 deg"), std::string::npos) << p[1];
  for (const auto& panel : p) {  // three J curves per panel, none labelled with a blade angle
    EXPECT_EQ(std::regex_search(panel, std::regex("title 'J = 0.45'")), true) << panel;
    EXPECT_EQ(panel.find("beta75 = ", panel.find("plot ")), std::string::npos) << panel;
  }
  EXPECT_TRUE(fs::exists(dir / "fig5_CT_beta15.gp"));
  EXPECT_TRUE(fs::exists(dir / "fig5_CT_beta25.gp"));
}

TEST_F(SweepFigures, EachMetalLineIsDashedInItsCurvesColour) {
  for (const auto& panel : panels(gp)) {
    // curve k: ... index N using 1:2 with linespoints lw 2 lc rgb '#xxxxxx' title "J = ..."
    std::vector<std::string> curve_colours, metal_colours;
    const std::regex curve("index [0-9]+ using 1:2 with [a-z]+ lw 2 lc rgb '(#[0-9A-Fa-f]{6})'");
    const std::regex metal("\\n *[-0-9.e]+ with lines dt 2 lw 1.5 lc rgb '(#[0-9A-Fa-f]{6})' notitle");
    for (std::sregex_iterator m(panel.begin(), panel.end(), curve), e; m != e; ++m) curve_colours.push_back((*m)[1]);
    for (std::sregex_iterator m(panel.begin(), panel.end(), metal), e; m != e; ++m) metal_colours.push_back((*m)[1]);
    ASSERT_EQ(curve_colours.size(), 3u) << panel;
    EXPECT_EQ(metal_colours, curve_colours) << panel;
    EXPECT_EQ(std::set<std::string>(curve_colours.begin(), curve_colours.end()).size(), 3u) << panel;
    // one key sample stands for the three metal lines
    EXPECT_NE(panel.find("keyentry with lines dt 2"), std::string::npos) << panel;
  }
}

TEST_F(SweepFigures, TheKeyIsBelowThePlotNotBesideIt) {
  for (const auto& panel : panels(gp)) {
    EXPECT_NE(panel.find("set key outside below"), std::string::npos) << panel;
    EXPECT_EQ(panel.find("outside right"), std::string::npos) << panel;
  }
}

TEST_F(SweepFigures, NoYellowAndNoColourLeftToGnuplot) {
  for (const fs::path& f : {dir / "fig5_CT.gp", dir / "fig6_CP.gp", dir / "fig7_eta.gp", dir / "fig5_CT_beta15.gp"}) {
    const std::string s = read(f);
    for (const std::regex& item : {std::regex("using 1:2 with [a-z]+ lw 2 (?!lc rgb)"), std::regex("yellow|#[Ff]0[Ee]442")})
      EXPECT_FALSE(std::regex_search(s, item)) << f;
  }
}

}  // namespace
}  // namespace propopt
