// The problem-file loader: the expressions reproduce the legacy driver's function values bit for
// bit (reference/conmin-legacy/<case>/calls.csv, both builds), integer powers follow gfortran's
// multiplication chains, and every defect of a file is an InputError naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "conmin_lab/problem.hpp"
#include "conmin_lab/problem_expression.hpp"
#include "legacy_reference.hpp"
#include "propopt/base/errors.hpp"

namespace {

const std::filesystem::path kLegacy = std::filesystem::path(PROPOPT_SOURCE_DIR) / "reference/conmin-legacy";

// x**n printed by gfortran 12.2 (-O0, ES25.17) for x = 1.1d0, n = 2..8, and x**(-3).
TEST(FortranPower, MatchesGfortranIntegerPowersOfOnePointOne) {
  const double expected[] = {1.21000000000000019E+00, 1.33100000000000041E+00, 1.46410000000000040E+00,
                             1.61051000000000055E+00, 1.77156100000000083E+00, 1.94871710000000120E+00,
                             2.14358881000000112E+00};
  for (int n = 2; n <= 8; ++n) EXPECT_EQ(propopt::fortran_power(1.1, n), expected[n - 2]) << "n = " << n;
  EXPECT_EQ(propopt::fortran_power(1.1, -3), 7.51314800901577540E-01);
}

TEST(FortranPower, UsesTheGfortranChainNotPow) {
  const double x = 1.1;
  EXPECT_EQ(propopt::fortran_power(x, 4), (x * x) * (x * x));
  EXPECT_EQ(propopt::fortran_power(x, 5), x * ((x * x) * (x * x)));
  EXPECT_EQ(propopt::fortran_power(x, 6), (x * x) * ((x * x) * (x * x)));
  EXPECT_EQ(propopt::fortran_power(x, 0), 1.0);
  EXPECT_EQ(propopt::fortran_power(2.0, 0.5), std::sqrt(2.0));
}

class LegacyProblemFile : public testing::TestWithParam<std::string> {};

// Every value request in both reference traces: the loader's objective and constraints at the
// requested x equal the values the Fortran driver returned, to the last bit.
TEST_P(LegacyProblemFile, ReproducesEveryLegacyFunctionValueExactly) {
  const auto dir = kLegacy / GetParam();
  const auto problem = propopt::load_conmin_problem(dir / "problem.json");
  for (const char* file : {"calls.csv", "calls.r8.csv"}) {
    const auto trace = legacy::read_trace(dir / file);
    ASSERT_EQ(trace.ndv, problem.ndv());
    ASSERT_EQ(trace.ncon, problem.ncon());
    for (const auto& row : trace.rows) {
      if (row.kind != "obj") continue;
      const auto e = problem.evaluate(row.x);
      EXPECT_EQ(e.obj, row.obj) << file << " call " << row.call;
      for (std::size_t j = 0; j < row.g.size(); ++j) EXPECT_EQ(e.g[j], row.g[j]) << file << " call " << row.call << " g" << j + 1;
    }
  }
}

// Every gradient request: the objective gradient of the file equals the DF the driver returned.
TEST_P(LegacyProblemFile, ReproducesEveryLegacyObjectiveGradientExactly) {
  const auto dir = kLegacy / GetParam();
  const auto problem = propopt::load_conmin_problem(dir / "problem.json");
  if (problem.nfdg() == 0) GTEST_SKIP() << "NFDG=0: no gradient requests";
  const auto trace = legacy::read_trace(dir / "calls.csv");
  const auto gradients = legacy::read_gradients(dir / "gradients.csv", problem.ndv());
  ASSERT_FALSE(gradients.empty());
  for (const auto& grad : gradients) {
    const auto row = std::find_if(trace.rows.begin(), trace.rows.end(), [&](const auto& r) { return r.call == grad.call; });
    ASSERT_NE(row, trace.rows.end());
    ASSERT_EQ(row->kind, "grad");
    const auto df = problem.objective_gradient(row->x);
    for (std::size_t i = 0; i < df.size(); ++i) EXPECT_EQ(df[i], grad.df[i]) << "call " << grad.call << " df" << i + 1;
  }
}

INSTANTIATE_TEST_SUITE_P(AllPublicCases, LegacyProblemFile, testing::ValuesIn(legacy::legacy_case_names(kLegacy)),
                         [](const auto& case_info) { return case_info.param; });

// tp37/problem.md: HS37 with bounds [0, 42], NFDG=1, two linear-looking but ISC=0 constraints.
TEST(ConminProblemFile, Tp37FieldsAsInTheLegacyCase) {
  const auto p = propopt::load_conmin_problem(kLegacy / "tp37/problem.json");
  EXPECT_EQ(p.name, "tp37");
  ASSERT_EQ(p.ndv(), 3u);
  ASSERT_EQ(p.ncon(), 2u);
  EXPECT_TRUE(p.has_side_constraints);
  EXPECT_EQ(p.lower, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(p.upper, (std::vector<double>{42, 42, 42}));
  EXPECT_EQ(p.isc, (std::vector<int>{0, 0}));
  EXPECT_EQ(p.nfdg(), 1);
  EXPECT_EQ(p.option("FDCH"), 0.0001);
  EXPECT_EQ(p.option("CTMIN"), 1e-06);
  EXPECT_TRUE(p.has_all_constraint_gradients());
  EXPECT_EQ(p.objective(p.initial), -1000.0);  // calls.csv call 1
  EXPECT_EQ(p.constraint_gradient(0, p.initial), (std::vector<double>{1, 2, 2}));
}

// manual_ex3: only lower bounds in the manual, but upper 1e10 in the file; NFDG=2.
TEST(ConminProblemFile, ThreeBarTrussHasNoConstraintGradients) {
  const auto p = propopt::load_conmin_problem(kLegacy / "manual_ex3_three_bar_truss/problem.json");
  EXPECT_EQ(p.ncon(), 6u);
  EXPECT_TRUE(p.has_objective_gradient());
  EXPECT_FALSE(p.has_constraint_gradient(0));
  EXPECT_EQ(p.option("LINOBJ"), 1.0);
}

// A minimal valid file with one edit; the message must name `field`.
void expect_rejected(const std::string& json, const std::string& field) {
  try {
    (void)propopt::parse_conmin_problem(json, "case.json");
    ADD_FAILURE() << "accepted: " << json;
  } catch (const propopt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(ConminProblemFile, UnboundedVariableGetsTheMissingBoundWhenAnotherIsBounded) {
  const auto p = propopt::parse_conmin_problem(
      R"J({"variables":[{"name":"a","initial":1,"lower":0},{"name":"b","initial":2}],"objective":{"expression":"a^2+b^2"}})J",
      "case.json");
  EXPECT_TRUE(p.has_side_constraints);
  EXPECT_EQ(p.upper[0], 1e20);
  EXPECT_EQ(p.lower[1], -1e20);
  EXPECT_EQ(p.objective(p.initial), 5.0);
}

TEST(ConminProblemFile, DefectsAreRejectedNamingTheField) {
  expect_rejected(R"J({"variables":[],"objective":{"expression":"1"}})J", "NDV = 0");
  expect_rejected(R"J({"variables":[{"name":"a","initial":1,"lower":2,"upper":1}],"objective":{"expression":"a"}})J",
                  "variables[0] (a): lower 2 > upper 1");
  expect_rejected(R"J({"variables":[{"name":"a","initial":1}],"objective":{"expression":"a+"}})J", "objective.expression");
  expect_rejected(R"J({"variables":[{"name":"a","initial":1}],"objective":{"expression":"a+y"}})J", "unknown variable \"y\"");
  expect_rejected(R"J({"variables":[{"name":"a","initial":1}],"objective":{"expression":"a","gradient":["1","2"]}})J",
                  "objective.gradient: has 2 entries, expected 1");
  expect_rejected(R"J({"variables":[{"name":"a","initial":1}],"objective":{"expression":"a"},"options":{"NFDG":1}})J",
                  "objective.gradient: missing");
  expect_rejected(R"J({"variables":[{"name":"a","initial":1}],"objective":{"expression":"a"},"options":{"NFDGG":1}})J",
                  "options.NFDGG: unknown option name");
  expect_rejected(R"J({"variables":[{"name":"a","initial":1}],"objective":{"expression":"a"},"options":{"NFDG":3}})J",
                  "options.NFDG: 3 is outside the allowed range [0, 2]");
  expect_rejected(R"J({"variables":[{"name":"a","initial":-1}],"objective":{"expression":"sqrt(a)"}})J",
                  "objective.expression: \"sqrt(a)\" is NaN at the initial point");
  expect_rejected(R"J({"variables":[{"name":"a","initial":0}],"objective":{"expression":"a"},"constraints":[{"expression":"1/a"}]})J",
                  "constraints[0].expression: \"1/a\" is +Inf");
  expect_rejected(R"J({"variables":[{"name":"a","initial":1}],"objective":{"expression":"a"},"constraints":[{"expression":"a","gradient":["1"]}],"options":{"NFDG":1}})J",
                  "objective.gradient: missing");
  expect_rejected(R"J({"variables":[{"name":"a","initial":1}],"objective":{"expression":"a","gradient":["1"]},"constraints":[{"expression":"a"}],"options":{"NFDG":1}})J",
                  "constraints[0].gradient: missing");
  expect_rejected(R"J({"variables":[{"name":"a","initial":1}],"objective":{"expression":"a"},"extra":1})J", "extra is not a known key (allowed: constraints, description, known_optimum, name, objective, options, variables)");
  // known_optimum: one finite x per variable (a teaching marker; f optional).
  expect_rejected(R"J({"variables":[{"name":"a","initial":1}],"objective":{"expression":"a"},"known_optimum":{"x":[1,2]}})J",
                  "known_optimum.x: has 2 entries, expected NDV = 1");
  expect_rejected(R"J({"variables":[{"name":"a","initial":1}],"objective":{"expression":"a"},"known_optimum":{"y":1}})J",
                  "known_optimum.y is not a known key");
  expect_rejected(R"J({"variables":[{"name":"a","initial":1}],)J", "not valid JSON");
}

}  // namespace
