// conmin_diff on the legacy printouts and traces of reference/conmin-legacy: round-off noise of
// the kind an archived printout from another machine shows is accepted, a divergence planted at a
// known iteration is found there and named.
#include <conmin_diff/conmin_diff.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <utility>
#include <sstream>
#include <string>
#include <vector>

#include "printout_text.hpp"

namespace {

using namespace printout_text;

/// Replaces the first occurrence of `from` in line k by `to`.
void replace_in(std::vector<std::string>& lines, std::size_t k, const std::string& from,
                const std::string& to) {
  const auto pos = lines[k].find(from);
  ASSERT_NE(pos, std::string::npos) << lines[k];
  lines[k].replace(pos, from.size(), to);
}

TEST(ConminDiffNumbers, GluedEFieldsAndThreeDigitExponentsAreSeparateNumbers) {
  // Fortran writes negative E fields without a separating blank, and Ew.d drops the E for
  // |exponent| > 99.
  const std::string a = " C O N M I N\n       1)   -0.10000E+01-0.60000E+01  0.12345-100\n";
  const std::string b = " C O N M I N\n       1)   -0.10000E+01-0.60001E+01  0.12345-100\n";
  const auto c = conmin_diff::compare(a, b, {});
  EXPECT_EQ(c.numbers_compared, 4u);  // the row label and three values
  EXPECT_EQ(c.numbers_roundoff, 1u);  // -0.60000E+01 vs -0.60001E+01: one unit of the last digit
  EXPECT_EQ(c.numbers_differ, 0u);
  EXPECT_TRUE(c.same());
}

TEST(ConminDiffNumbers, TwoUnitsOfTheLastDigitAreADifference) {
  const std::string a = " C O N M I N\n     OBJ =   0.310000E+02\n";
  const std::string b = " C O N M I N\n     OBJ =   0.310002E+02\n";
  const auto c = conmin_diff::compare(a, b, {});
  ASSERT_FALSE(c.same());
  ASSERT_TRUE(c.first);
  EXPECT_EQ(c.first->quantity, "OBJ");
  EXPECT_EQ(c.first->a, "0.310000E+02");
  EXPECT_EQ(c.first->b, "0.310002E+02");
}

TEST(ConminDiffNumbers, ExponentsBeyondAnIntReadAsZeroOrInfinity) {
  // Found by the conmin_diff fuzz target: E-2147483648 overflowed the int holding the exponent
  // when the unit of the last digit was computed. Such values are 0 (or infinite) as strtod
  // reads them, so two of them are the same.
  const std::string a = " C O N M I N\n     OBJ =   0.5E-2147483648  0.5E+99999999999999999999\n";
  const std::string b = " C O N M I N\n     OBJ =   0.6E-2147483648  0.6E+99999999999999999999\n";
  const auto c = conmin_diff::compare(a, b, {0.0, 0.0});
  EXPECT_EQ(c.numbers_compared, 2u);
  EXPECT_TRUE(c.same());
}

TEST(ConminDiffPrintout, RowLabelBeyondAnyIndexContinuesTheNumbering) {
  // Found by the conmin_diff fuzz target: a row label of 1.3e72 was cast to int. A label beyond
  // 1e9 is no index of a vector, so the row's values are numbered on from the row above.
  const std::string label(73, '1');
  const std::string head =
      " C O N M I N\n     CONSTRAINT VALUES (G-VECTOR)\n       1)   -0.10000E+01  0.20000E+01  0.50000E+00\n";
  const std::string a = head + "       " + label + ")    0.30000E+01\n";
  const std::string b = head + "       " + label + ")    0.40000E+01\n";
  const auto c = conmin_diff::compare(a, b, {});
  ASSERT_TRUE(c.first);
  EXPECT_EQ(c.first->quantity, "G(4)");
  EXPECT_EQ(c.first->line_a, 4);
}

TEST(ConminDiffPrintout, ManualExample1WithNearZeroNoiseIsTheSame) {
  // Manual Example 1 at IPRINT=5 (reference/conmin-legacy/manual_ex1_rosen_suzuki_fd): its active
  // constraints are printed as values like -0.88818E-14. An archived printout from another
  // machine has other round-off there; plant that noise (a different value of order 1e-15, sign
  // flips included) in every printed number below 1e-10.
  const std::string a = read(kLegacy + "manual_ex1_rosen_suzuki_fd/legacy-output.txt");
  auto lines = lines_of(a);
  // Each pair: a near-zero value as printed (with the blank or sign before it) and the noisy
  // value of the same width.
  const std::vector<std::pair<std::string, std::string>> noise = {
      {"-0.88818E-14", " 0.11102E-15"}, {"-0.17764E-14", " 0.44409E-15"},
      {" 0.17764E-14", "-0.44409E-15"}, {" 0.26645E-14", " 0.24425E-14"},
      {"-0.8882E-14", " 0.1110E-15"},   {"-0.1776E-14", " 0.4441E-15"},
      {" 0.1776E-14", "-0.4441E-15"},   {" 0.2665E-14", " 0.2442E-14"}};
  int planted = 0;
  std::vector<std::string> noisy;
  for (auto line : lines) {
    for (const auto& [tiny, other] : noise)
      for (auto pos = line.find(tiny); pos != std::string::npos; pos = line.find(tiny)) {
        line.replace(pos, tiny.size(), other);
        ++planted;
      }
    noisy.push_back(line);
  }
  ASSERT_GE(planted, 10);
  const std::string b = join(noisy);
  ASSERT_NE(a, b);  // plain diff would report every one of those lines
  const auto c = conmin_diff::compare(a, b, {});
  EXPECT_TRUE(c.same()) << conmin_diff::describe(c);
  EXPECT_GT(c.numbers_compared, 500u);
  EXPECT_LT(c.max_abs_difference, 1e-13);
}

TEST(ConminDiffPrintout, DivergencePlantedInIterationThreeIsFoundThere) {
  // TP37 at IPRINT=5 (reference/conmin-legacy/tp37): change X(2) of the design printed at the end
  // of iteration 3.
  const std::string a = read(kLegacy + "tp37/legacy-output.txt");
  auto lines = lines_of(a);
  const auto it3 = find_line(lines, "BEGIN ITERATION NUMBER    3");
  const auto x_heading = find_line(lines, "DECISION VARIABLES (X-VECTOR)", it3);
  const std::string row = lines[x_heading + 1];
  // "       1)    0.xxxxxE+02  0.yyyyyE+02 ...": alter the second value's leading digits.
  const auto second = row.find("0.", row.find("0.") + 1);
  ASSERT_NE(second, std::string::npos);
  std::string altered = row;
  altered[second + 2] = altered[second + 2] == '9' ? '1' : static_cast<char>(altered[second + 2] + 1);
  lines[x_heading + 1] = altered;
  const auto c = conmin_diff::compare(a, join(lines), {});
  ASSERT_FALSE(c.same());
  ASSERT_TRUE(c.first);
  EXPECT_EQ(c.first->where, "iteration 3");
  EXPECT_EQ(c.first->quantity, "X(2)");
  EXPECT_EQ(c.first->line_a, static_cast<int>(x_heading) + 2);
  EXPECT_EQ(c.numbers_differ, 1u);
}

TEST(ConminDiffPrintout, ChangedActiveSetIsNamed) {
  // Manual Example 1: the active constraints of the final information are 1 and 3; say 1 and 2.
  const std::string a = read(kLegacy + "manual_ex1_rosen_suzuki_fd/legacy-output.txt");
  auto lines = lines_of(a);
  const auto final_info = find_line(lines, "FINAL OPTIMIZATION INFORMATION");
  const auto numbers = find_line(lines, "CONSTRAINT NUMBERS ARE", final_info);
  replace_in(lines, numbers + 1, "1    3", "1    2");
  const auto c = conmin_diff::compare(a, join(lines), {});
  ASSERT_TRUE(c.first);
  EXPECT_EQ(c.first->where, "final information");
  EXPECT_EQ(c.first->quantity, "active constraints");
  EXPECT_EQ(c.first->a, "3");
  EXPECT_EQ(c.first->b, "2");
}

TEST(ConminDiffPrintout, IprintTwoLayoutAlignsByIteration) {
  // Manual Example 1 at the manual's IPRINT=2: one "ITER = n OBJ = ..." block per iteration.
  const std::string a = read(kLegacy + "manual_ex1_rosen_suzuki_fd/legacy-output-manual-iprint2.txt");
  auto lines = lines_of(a);
  const auto iter5 = find_line(lines, "ITER =    5");
  const auto g = find_line(lines, "CONSTRAINT VALUES (G-VECTOR)", iter5);
  // G(2) = -0.14382E+01 becomes -0.14482E+01.
  replace_in(lines, g + 1, "-0.14382E+01", "-0.14482E+01");
  const auto c = conmin_diff::compare(a, join(lines), {});
  ASSERT_TRUE(c.first);
  EXPECT_EQ(c.first->where, "iteration 5");
  EXPECT_EQ(c.first->quantity, "G(2)");
}

TEST(ConminDiffPrintout, ExtraIterationIsATextDifference) {
  const std::string a = read(kLegacy + "manual_ex1_rosen_suzuki_fd/legacy-output-manual-iprint2.txt");
  auto lines = lines_of(a);
  const auto iter5 = find_line(lines, "ITER =    5");
  lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(iter5),
              lines.begin() + static_cast<std::ptrdiff_t>(iter5) + 1);
  const auto c = conmin_diff::compare(a, join(lines), {});
  EXPECT_FALSE(c.same());
  ASSERT_TRUE(c.first);
  EXPECT_EQ(c.first->quantity, "text");
}

TEST(ConminDiffTrace, DivergencePlantedAtCall57IsFoundThere) {
  // Manual Example 1's call trace (reference/conmin-legacy/manual_ex1_rosen_suzuki_fd): change
  // G(2) returned at call 57 in its 9th significant digit (beyond rtol = 1e-10).
  const std::string a = read(kLegacy + "manual_ex1_rosen_suzuki_fd/calls.csv");
  auto lines = lines_of(a);
  ASSERT_GT(lines.size(), 57u);
  std::string& row = lines[57];  // line 1 is the header
  ASSERT_EQ(row.rfind("57,", 0), 0u);
  std::vector<std::string> fields;
  std::stringstream s(row);
  for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
  const std::size_t g2 = 2 + 4 + 1 + 1;  // call, kind, x1..x4, obj, g1 -> g2
  const double v = std::stod(fields[g2]);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%25.17E", v * (1 + 1e-8));
  fields[g2] = buf;
  row.clear();
  for (std::size_t k = 0; k < fields.size(); ++k) row += (k ? "," : "") + fields[k];
  const auto c = conmin_diff::compare(a, join(lines), {});
  ASSERT_TRUE(c.first);
  EXPECT_EQ(c.first->where.rfind("call 57 (iteration ", 0), 0u) << c.first->where;
  EXPECT_EQ(c.first->quantity, "G(2)");
  EXPECT_EQ(c.numbers_differ, 1u);
  // A looser tolerance accepts it.
  EXPECT_TRUE(conmin_diff::compare(a, join(lines), {1e-6, 1e-12}).same());
}

TEST(ConminDiffTrace, TraceAgainstItselfIsTheSame) {
  const std::string a = read(kLegacy + "manual_ex3_three_bar_truss/calls.csv");
  const auto c = conmin_diff::compare(a, a, {});
  EXPECT_TRUE(c.same());
  EXPECT_GT(c.numbers_compared, 100u);
}

TEST(ConminDiffInput, KindsMustMatchAndBeRecognised) {
  const std::string trace = read(kLegacy + "tp37/calls.csv");
  const std::string printout = read(kLegacy + "tp37/legacy-output.txt");
  EXPECT_THROW(conmin_diff::compare(trace, printout, {}), conmin_diff::InputError);
  EXPECT_THROW(conmin_diff::compare("hello\nworld\n", printout, {}), conmin_diff::InputError);
  std::string bad = trace;
  bad.replace(bad.find("\n1,obj,") + 7, 3, "abc");  // X(1) of call 1
  EXPECT_THROW(conmin_diff::compare(trace, bad, {}), conmin_diff::InputError);
}

}  // namespace
