// Answering in place (Solver::values_target, gradient_target, constraint_gradient_target and the
// set_*_in_place calls) is the legacy caller's way of writing G, DF and the gradients straight
// into CONMIN's arrays. A run answered that way must be the run answered through set_values /
// set_gradient, bit for bit: every requested x, the final design and the printed report.
#include <gtest/gtest.h>

#include <conmin/conmin.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "legacy_case.hpp"
#include "reference_problems.hpp"

namespace {

struct Outcome {
  std::vector<std::vector<double>> requested_x;  // x() at every request, in order
  std::vector<double> x, g;
  double obj = 0;
  int iterations = 0;
  std::string report;
};

/// One run of `rp` at IPRINT 5, answered through copies or in place.
Outcome run(const conmin_test::ReferenceProblem& rp, conmin::Options options, bool in_place) {
  const auto& p = rp.problem;
  options.iprint = 5;
  std::ostringstream report;
  conmin::Solver s({p.ndv, p.ncon, rp.x0, p.lower, p.upper, p.isc}, options, &report);
  const auto n = static_cast<std::size_t>(p.ndv);
  std::vector<double> g(static_cast<std::size_t>(p.ncon)), df(n), dg(g.size() * n);
  Outcome out;
  for (auto r = s.next(); r != conmin::Request::finished; r = s.next()) {
    const auto x = s.x();
    out.requested_x.emplace_back(x.begin(), x.end());
    if (r == conmin::Request::evaluate) {
      double f = 0;
      if (in_place) {
        p.values(x, f, s.values_target());
        s.set_values_in_place(f);
      } else {
        p.values(x, f, g);
        s.set_values(f, g);
      }
      continue;
    }
    const auto wanted = s.wanted_constraint_gradients();
    if (in_place) {
      p.gradient(x, s.gradient_target(), dg, wanted);
      if (options.nfdg == 1)
        for (std::size_t k = 0; k < wanted.size(); ++k) {
          const auto target = s.constraint_gradient_target(k);
          for (std::size_t i = 0; i < n; ++i)
            target[i] = dg[static_cast<std::size_t>(wanted[k]) * n + i];
        }
      s.set_gradient_in_place();
    } else {
      p.gradient(x, df, dg, wanted);
      std::vector<double> used;
      if (options.nfdg == 1)
        for (int j : wanted)
          for (std::size_t i = 0; i < n; ++i) used.push_back(dg[static_cast<std::size_t>(j) * n + i]);
      s.set_gradient(df, used);
    }
  }
  out.x.assign(s.x().begin(), s.x().end());
  out.g.assign(s.g().begin(), s.g().end());
  out.obj = s.obj();
  out.iterations = s.iteration();
  out.report = report.str();
  return out;
}

struct Case {
  std::string legacy_case;
  std::string problem;
  int nscal = 0;  // added to the legacy settings: scaling changes x() from X to an unscaled copy
};

class InPlaceAnswers : public ::testing::TestWithParam<Case> {};

// Finite differences (NFDG = 0), analytic gradients (NFDG = 1), analytic DF with a linear
// objective and bounds (NFDG = 2), bounds with analytic gradients, and NFDG = 1 with NSCAL > 0.
TEST_P(InPlaceAnswers, SameRunBitForBitAsCopiedAnswers) {
  const auto& c = GetParam();
  auto lc = conmin_test::load_legacy_case(c.legacy_case, false);
  if (c.nscal != 0) lc.options.nscal = c.nscal;
  auto rp = conmin_test::reference_problem_of(lc, c.problem);
  const Outcome copied = run(rp, lc.options, false);
  const Outcome in_place = run(rp, lc.options, true);
  ASSERT_GT(copied.requested_x.size(), 10u);
  EXPECT_EQ(copied.requested_x, in_place.requested_x);  // vector<double> ==: bit for bit
  EXPECT_EQ(copied.x, in_place.x);
  EXPECT_EQ(copied.g, in_place.g);
  EXPECT_EQ(copied.obj, in_place.obj);
  EXPECT_EQ(copied.iterations, in_place.iterations);
  EXPECT_EQ(copied.report, in_place.report);
}

INSTANTIATE_TEST_SUITE_P(
    LegacyCases, InPlaceAnswers,
    ::testing::Values(Case{"manual_ex1_rosen_suzuki_fd", "rosen_suzuki"},
                      Case{"manual_ex2_rosen_suzuki_analytic", "rosen_suzuki"},
                      Case{"manual_ex3_three_bar_truss", "three_bar_truss"},
                      Case{"hs35_analytic", "hs35"},
                      Case{"manual_ex2_rosen_suzuki_analytic", "rosen_suzuki", 1}),
    [](const ::testing::TestParamInfo<Case>& param_info) {
      return param_info.param.legacy_case + (param_info.param.nscal != 0 ? "_nscal" : "");
    });

// The targets exist only for their request: out of protocol they throw instead of handing out
// storage the algorithm is about to read.
TEST(InPlaceAnswers, TargetsOnlyForThePendingRequest) {
  const auto rp = conmin_test::reference_problem("rosen_suzuki");
  const auto& p = rp.problem;
  conmin::Options o;
  o.nfdg = 1;
  conmin::Solver s({p.ndv, p.ncon, rp.x0, p.lower, p.upper, p.isc}, o);
  EXPECT_THROW(s.values_target(), std::invalid_argument);  // nothing pending yet
  ASSERT_EQ(s.next(), conmin::Request::evaluate);
  EXPECT_EQ(s.values_target().size(), static_cast<std::size_t>(p.ncon));
  EXPECT_THROW(s.gradient_target(), std::invalid_argument);
  EXPECT_THROW(s.set_gradient_in_place(), std::invalid_argument);
  double f = 0;
  p.values(s.x(), f, s.values_target());
  s.set_values_in_place(f);
  ASSERT_EQ(s.next(), conmin::Request::gradient);
  EXPECT_EQ(s.gradient_target().size(), static_cast<std::size_t>(p.ndv));
  const auto wanted = s.wanted_constraint_gradients().size();
  EXPECT_THROW(s.constraint_gradient_target(wanted), std::invalid_argument);
  EXPECT_THROW(s.values_target(), std::invalid_argument);
}

}  // namespace
