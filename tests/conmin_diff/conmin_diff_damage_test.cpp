// conmin_diff on what a legacy user feeds it: a printout with two runs, a driver's own lines
// (one starting "ITER ="), propopt's VERDICT block, a printout cut short (in the middle of a
// number, too), a deleted banner, and tolerances that are no tolerance.
#include <conmin_diff/conmin_diff.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "printout_text.hpp"

namespace {

using namespace printout_text;

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

// TP37 at IPRINT = 5 and HS35 at IPRINT = 5 (reference/conmin-legacy).
const std::string kTp37 = read(kLegacy + "tp37/legacy-output.txt");
const std::string kHs35 = read(kLegacy + "hs35_analytic/legacy-output.txt");

TEST(ConminDiffRuns, TwoRunsInOneFileAreMatchedInOrder) {
  // A driver that runs TP37 and then HS35 writes both printouts to unit 6: blocks with the same
  // key ("iteration 1", "final information") come twice. The file is the same as itself, and a
  // change in the second run is found in the second run.
  const std::string both = kTp37 + kHs35;
  EXPECT_TRUE(conmin_diff::compare(both, both, {}).same());
  auto lines = lines_of(kHs35);
  const auto it2 = find_line(lines, "BEGIN ITERATION NUMBER    2");
  const auto obj = find_line(lines, "OBJ =", it2);
  lines[obj] = "     OBJ =   0.999999E+01";
  const auto c = conmin_diff::compare(both, kTp37 + join(lines), {});
  ASSERT_TRUE(c.first);
  EXPECT_EQ(c.first->where, "run 2: iteration 2") << conmin_diff::describe(c);
  EXPECT_EQ(c.first->line_a, static_cast<int>(lines_of(kTp37).size() + obj + 1));
}

TEST(ConminDiffDriver, DriverLinesAreListedApartAndCanBeLeftOut) {
  // The driver writes a title before the banner and "ITER = n  X = ..." from its analysis
  // routine: not CONMIN's layouts, so they start no block and are compared apart from CONMIN's.
  auto lines = lines_of(kTp37);
  const auto it3 = find_line(lines, "BEGIN ITERATION NUMBER    3");
  lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(it3) + 1, " ITER = 3  ANALYSIS CALLED, X1 = 24.0");
  lines.insert(lines.begin(), " TP37 DRIVER, RUN OF 12 DEC");
  const std::string with_driver = join(lines);
  EXPECT_TRUE(conmin_diff::compare(with_driver, with_driver, {}).same());
  const auto c = conmin_diff::compare(kTp37, with_driver, {});
  EXPECT_FALSE(c.same());  // by default the driver's lines are compared
  EXPECT_EQ(c.text_differ, 2u) << conmin_diff::describe(c);  // and nothing else differs
  EXPECT_EQ(c.driver_b.count, 2u);
  EXPECT_EQ(c.driver_b.first_line, 1);
  const auto d = conmin_diff::compare(kTp37, with_driver, {}, {.ignore_driver_lines = true});
  EXPECT_TRUE(d.same()) << conmin_diff::describe(d);
  EXPECT_TRUE(has(conmin_diff::describe(d), "driver lines (not CONMIN's): A: none, B: 2 from line 1; left out"))
      << conmin_diff::describe(d);
}

TEST(ConminDiffVerdict, PropoptsVerdictIsLeftOutAndSaidSo) {
  // report.txt of `propopt conmin --iprint 5` is the legacy printout followed by propopt's
  // VERDICT block (tools/conmin_lab/src/verdict.cpp).
  const std::string report = kTp37 +
      "\n\n     VERDICT (propopt: first-order optimality check at the final point, after CONMIN's run)\n"
      "     stop: ABS(1-OBJ(I-1)/OBJ(I)) LESS THAN DELFUN FOR 3 ITERATIONS\n"
      "     verdict: KKT point\n     multiplier of G(1) = 144  (slack 5.13e-09)\n";
  const auto c = conmin_diff::compare(kTp37, report, {});
  EXPECT_TRUE(c.same()) << conmin_diff::describe(c);
  EXPECT_EQ(c.verdict_b.count, 4u);
  EXPECT_TRUE(has(conmin_diff::describe(c), "propopt's VERDICT block: A: none, B: 4 from line"));
  EXPECT_TRUE(has(conmin_diff::describe(c), "left out of the comparison (--compare-verdict compares it)"));
  const auto d = conmin_diff::compare(kTp37, report, {}, {.compare_verdict = true});
  EXPECT_FALSE(d.same());
  ASSERT_TRUE(d.first);
  EXPECT_EQ(d.first->where, "verdict");
  EXPECT_TRUE(d.truncated.empty()) << d.truncated;  // A ended with its run, B has one more block
}

TEST(ConminDiffTruncated, PrintoutCutShortIsTruncatedAtItsLastLine) {
  // TP37 cut after line 800 (inside an iteration).
  const auto lines = lines_of(kTp37);
  const std::string cut = join(lines, 0, 800);
  const auto c = conmin_diff::compare(kTp37, cut, {});
  EXPECT_FALSE(c.same());
  std::size_t last = 799;
  while (lines[last].find_first_not_of(' ') == std::string::npos) --last;
  EXPECT_EQ(c.truncated.rfind("B is truncated at line " + std::to_string(last + 1) + " (A goes on at line ", 0), 0u)
      << c.truncated;
  EXPECT_TRUE(has(conmin_diff::describe(c), "B is truncated at line")) << conmin_diff::describe(c);
  // Cut in the middle of a line (no line end): that line is compared, not taken for a driver's.
  const std::string mid_line = kTp37.substr(0, kTp37.find("SEARCH DIRECTION (S-VECTOR)") + 10);
  const auto m = conmin_diff::compare(kTp37, mid_line, {});
  ASSERT_TRUE(m.first);
  EXPECT_EQ(m.first->b, "\"SEARCH DIR\"") << conmin_diff::describe(m);
  EXPECT_EQ(m.driver_b.count, 0u);
  EXPECT_EQ(m.truncated.rfind("B is truncated at line " + std::to_string(m.first->line_b) + " (", 0), 0u)
      << m.truncated;
  // The other way round: A is the short one.
  EXPECT_EQ(conmin_diff::compare(cut, kTp37, {}).truncated.rfind("A is truncated at line", 0), 0u);
}

TEST(ConminDiffTruncated, NumberCutToItsFirstDigitsIsADifference) {
  // A printout cut in the middle of its last number, a near-zero constraint value: "0." is
  // within atol of 0.38369E-13, yet it is not the number printed.
  auto lines = lines_of(kTp37);
  const auto final_info = find_line(lines, "FINAL OPTIMIZATION INFORMATION");
  const auto g = find_line(lines, "CONSTRAINT VALUES (G-VECTOR)", final_info) + 1;
  lines[g] = "       1)   -0.72000E+02  0.38369E-13";
  const std::string whole = join(lines, 0, g + 1);
  lines[g] = "       1)   -0.72000E+02  0.";
  const auto c = conmin_diff::compare(whole, join(lines, 0, g + 1), {});
  EXPECT_FALSE(c.same()) << conmin_diff::describe(c);
  ASSERT_TRUE(c.first);
  EXPECT_EQ(c.first->a, "0.38369E-13");
  EXPECT_EQ(c.first->b, "0.");
  EXPECT_EQ(c.first->quantity, "G(2) (printed in another layout)");
  EXPECT_EQ(c.first->line_b, static_cast<int>(g) + 1);
}

TEST(ConminDiffBanner, DeletedBannerLineIsReportedWithItsLine) {
  auto lines = lines_of(kTp37);
  const auto banner = find_line(lines, "C O N M I N");
  lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(banner));
  const auto c = conmin_diff::compare(kTp37, join(lines), {});
  ASSERT_TRUE(c.first);
  EXPECT_EQ(c.first->where, "banner");
  EXPECT_EQ(c.first->quantity, "banner");
  EXPECT_EQ(c.first->line_a, static_cast<int>(banner) + 1);
  EXPECT_EQ(c.first->a, "\"*                    C O N M I N                    *\"");
  EXPECT_EQ(c.first->b, "(missing)");
  EXPECT_EQ(c.text_differ, 1u) << conmin_diff::describe(c);  // that line, not the whole file
  EXPECT_EQ(c.numbers_differ, 0u);
}

TEST(ConminDiffBanner, DeletedBannerBoxIsReportedAndTheRestAligned) {
  auto lines = lines_of(kTp37);
  const auto top = find_line(lines, "* * * * *");
  const auto bottom = find_line(lines, "* * * * *", top + 1);
  lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(top),
              lines.begin() + static_cast<std::ptrdiff_t>(bottom) + 1);
  const auto c = conmin_diff::compare(kTp37, join(lines), {});
  ASSERT_TRUE(c.first);
  EXPECT_EQ(c.first->where, "banner");
  EXPECT_EQ(c.first->quantity, "banner");
  EXPECT_EQ(c.first->line_a, static_cast<int>(top) + 1);
  EXPECT_EQ(c.first->b, "(missing)");
  EXPECT_GT(c.first->line_b, 0);  // where B goes on: its heading
  EXPECT_EQ(c.text_differ, 9u) << conmin_diff::describe(c);  // the nine lines of the box
  EXPECT_TRUE(has(conmin_diff::describe(c), "none in B (near its line ")) << conmin_diff::describe(c);
}

TEST(ConminDiffTolerance, MustBeFiniteAndNonNegative) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& tol : {conmin_diff::Tolerance{1e-10, inf}, conmin_diff::Tolerance{nan, 0},
                          conmin_diff::Tolerance{-1e-3, 0}, conmin_diff::Tolerance{0, -0.5}})
    EXPECT_THROW((void)conmin_diff::compare(kTp37, kTp37, tol), conmin_diff::InputError);
  try {
    (void)conmin_diff::compare(kTp37, kTp37, conmin_diff::Tolerance{1e-10, inf});
  } catch (const conmin_diff::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--atol must be a finite number >= 0, got inf");
  }
}

}  // namespace
