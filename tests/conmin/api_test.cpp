// The callback API against the legacy traces and against the reverse-communication core:
// identical call sequences, parallel finite differences bit-identical to serial, two solvers
// side by side, and "analysis failed" on NaN.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <conmin/conmin.hpp>
#include <limits>
#include <string>
#include <thread>

#include "legacy_case.hpp"
#include "reference_problems.hpp"

namespace {

using conmin_test::load_legacy_case;
using conmin_test::reference_problem;

conmin::MinimizeSettings settings_of(const conmin_test::LegacyCase& lc) {
  conmin::MinimizeSettings s;
  s.options = lc.options;
  s.record_calls = true;
  return s;
}

conmin::Problem with_case_bounds(conmin::Problem p, const conmin_test::LegacyCase& lc) {
  p.lower = lc.setup.lower;
  p.upper = lc.setup.upper;
  p.isc = lc.setup.isc;
  return p;
}

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

struct EndToEnd {
  std::string legacy_case;
  std::string problem;
};

class CallbackVsLegacy : public ::testing::TestWithParam<EndToEnd> {};

// The C++ reference problems, evaluated by the port itself, reproduce every call of the legacy
// run (x, obj and g to 1e-10 relative; reference/conmin-legacy/<case>/calls.csv).
TEST_P(CallbackVsLegacy, EveryCallWithin1e10) {
  const auto& c = GetParam();
  for (bool r8 : {false, true}) {
    const auto lc = load_legacy_case(c.legacy_case, r8);
    auto rp = reference_problem(c.problem);
    const auto sum = conmin::minimize(with_case_bounds(rp.problem, lc), rp.x0, settings_of(lc));
    ASSERT_EQ(sum.calls.size(), lc.calls.size()) << c.legacy_case << (r8 ? " r8" : "");
    for (std::size_t k = 0; k < lc.calls.size(); ++k) {
      const auto& a = sum.calls[k];
      const auto& e = lc.calls[k];
      ASSERT_EQ(a.gradient, e.gradient) << "call " << k + 1;
      ASSERT_EQ(a.iter, e.iter) << "call " << k + 1;
      ASSERT_EQ(a.finite_difference, e.finite_difference) << "call " << k + 1;
      for (std::size_t i = 0; i < e.x.size(); ++i)
        ASSERT_LE(rel(a.x[i], e.x[i]), 1e-10) << "call " << k + 1;
      ASSERT_LE(std::abs(a.obj - e.obj), 1e-10 * std::max(1.0, std::abs(e.obj)))
          << "call " << k + 1;
      for (std::size_t j = 0; j < e.g.size(); ++j)
        ASSERT_LE(std::abs(a.g[j] - e.g[j]), 1e-10 * std::max(1.0, std::abs(e.g[j])))
            << "call " << k + 1;
    }
    EXPECT_EQ(sum.iterations, lc.iterations);
  }
}

INSTANTIATE_TEST_SUITE_P(
    ReferenceProblems, CallbackVsLegacy,
    ::testing::Values(EndToEnd{"manual_ex1_rosen_suzuki_fd", "rosen_suzuki"},
                      EndToEnd{"manual_ex2_rosen_suzuki_analytic", "rosen_suzuki"},
                      EndToEnd{"manual_ex3_three_bar_truss", "three_bar_truss"},
                      EndToEnd{"tp37", "tp37"}, EndToEnd{"hs21_analytic", "hs21"},
                      EndToEnd{"hs21_fd", "hs21"}, EndToEnd{"hs35_analytic", "hs35"},
                      EndToEnd{"hs35_fd", "hs35"},
                      EndToEnd{"unc_rosenbrock2d_analytic", "rosenbrock2d"},
                      EndToEnd{"unc_rosenbrock2d_fd", "rosenbrock2d"},
                      EndToEnd{"unc_extrosen10_fd", "extrosen10"},
                      EndToEnd{"unc_quad5_fd", "quad5"}),
    [](const ::testing::TestParamInfo<EndToEnd>& param_info) {
      return param_info.param.legacy_case;
    });

// Drives the reverse-communication Solver by hand with the same functions.
std::vector<conmin::CallRecord> reverse_trace(const conmin_test::ReferenceProblem& rp,
                                              const conmin::Options& options) {
  const auto& p = rp.problem;
  conmin::Solver s({p.ndv, p.ncon, rp.x0, p.lower, p.upper, p.isc}, options);
  std::vector<conmin::CallRecord> calls;
  const auto n = static_cast<std::size_t>(p.ndv);
  std::vector<double> g(static_cast<std::size_t>(p.ncon)), df(n), dg(g.size() * n);
  for (auto r = s.next(); r != conmin::Request::finished; r = s.next()) {
    const auto x = s.x();
    if (r == conmin::Request::evaluate) {
      double f = 0;
      p.values(x, f, g);
      calls.push_back(
          {false, {x.begin(), x.end()}, f, g, s.finite_difference_point(), s.iteration()});
      s.set_values(f, g);
    } else {
      calls.push_back({true,
                       {x.begin(), x.end()},
                       s.obj(),
                       {s.g().begin(), s.g().end()},
                       false,
                       s.iteration()});
      p.gradient(x, df, dg, s.wanted_constraint_gradients());
      std::vector<double> wanted;
      if (options.nfdg == 1)
        for (int j : s.wanted_constraint_gradients())
          for (std::size_t i = 0; i < n; ++i)
            wanted.push_back(dg[static_cast<std::size_t>(j) * n + i]);
      s.set_gradient(df, wanted);
    }
  }
  return calls;
}

void expect_bitwise_equal(const std::vector<conmin::CallRecord>& a,
                          const std::vector<conmin::CallRecord>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].gradient, b[k].gradient) << "call " << k + 1;
    ASSERT_EQ(a[k].x, b[k].x) << "call " << k + 1;
    ASSERT_EQ(a[k].obj, b[k].obj) << "call " << k + 1;
    ASSERT_EQ(a[k].g, b[k].g) << "call " << k + 1;
    ASSERT_EQ(a[k].finite_difference, b[k].finite_difference) << "call " << k + 1;
    ASSERT_EQ(a[k].iter, b[k].iter) << "call " << k + 1;
  }
}

// Reverse communication and the callback API make the same calls, bit for bit (Rosen-Suzuki of
// the manual, Examples 1 and 2; 78 and 45 calls in calls.csv).
TEST(ReverseVsCallback, RosenSuzukiIdenticalTraces) {
  for (const char* c : {"manual_ex1_rosen_suzuki_fd", "manual_ex2_rosen_suzuki_analytic"}) {
    const auto lc = load_legacy_case(c, false);
    const auto rp = reference_problem("rosen_suzuki");
    const auto sum = conmin::minimize(rp.problem, rp.x0, settings_of(lc));
    const auto rev = reverse_trace(rp, lc.options);
    EXPECT_EQ(rev.size(), lc.calls.size());
    expect_bitwise_equal(sum.calls, rev);
  }
}

// Parallel finite differences: the same recorded calls and the same iterates, bit for bit, for
// NFDG = 0 (Rosen-Suzuki, HS35 with bounds, extended Rosenbrock), NFDG = 2 (three-bar truss)
// and with NSCAL > 0 scaling.
TEST(ParallelFiniteDifference, BitIdenticalToSerial) {
  struct Run {
    const char* legacy;
    const char* problem;
    int nscal;
  };
  for (const Run& run :
       {Run{"manual_ex1_rosen_suzuki_fd", "rosen_suzuki", 0}, Run{"hs35_fd", "hs35", 0},
        Run{"unc_extrosen10_fd", "extrosen10", 0},
        Run{"manual_ex3_three_bar_truss", "three_bar_truss", 0}, Run{"hs35_fd", "hs35", 2}}) {
    const auto lc = load_legacy_case(run.legacy, false);
    const auto rp = reference_problem(run.problem);
    auto serial = settings_of(lc);
    serial.options.nscal = run.nscal;
    auto parallel = serial;
    parallel.fd_threads = 4;
    auto problem = with_case_bounds(rp.problem, lc);
    std::atomic<int> evaluations{0}, off_main_thread{0};
    const auto main_thread = std::this_thread::get_id();
    auto inner = problem.values;
    problem.values = [&, inner](std::span<const double> x, double& f, std::span<double> g) {
      ++evaluations;
      if (std::this_thread::get_id() != main_thread) ++off_main_thread;
      inner(x, f, g);
    };
    const auto a = conmin::minimize(problem, rp.x0, serial);
    const int serial_evaluations = evaluations.exchange(0);
    EXPECT_EQ(off_main_thread.load(), 0);
    const auto b = conmin::minimize(problem, rp.x0, parallel);
    expect_bitwise_equal(a.calls, b.calls);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.obj, b.obj);
    // Every finite-difference point came from the worker threads and none was evaluated twice.
    EXPECT_EQ(evaluations.load(), serial_evaluations);
    EXPECT_EQ(off_main_thread.load(), a.finite_difference_calls);
    EXPECT_GT(a.finite_difference_calls, 0);
  }
}

// Two solvers advanced alternately give the traces they give alone (no shared state).
TEST(TwoSolvers, SideBySideEqualsAlone) {
  const auto lc1 = load_legacy_case("manual_ex1_rosen_suzuki_fd", false);
  const auto lc2 = load_legacy_case("unc_rosenbrock2d_analytic", false);
  conmin::Solver s1(lc1.setup, lc1.options), s2(lc2.setup, lc2.options);
  std::size_t k1 = 0, k2 = 0, g2 = 0;
  auto r1 = s1.next();
  auto r2 = s2.next();
  while (r1 != conmin::Request::finished || r2 != conmin::Request::finished) {
    if (r1 != conmin::Request::finished) {
      const auto& c = lc1.calls.at(k1++);
      ASSERT_EQ(std::vector<double>(s1.x().begin(), s1.x().end()), c.x);
      s1.set_values(c.obj, c.g);
      r1 = s1.next();
    }
    if (r2 != conmin::Request::finished) {
      const auto& c = lc2.calls.at(k2++);
      ASSERT_EQ(std::vector<double>(s2.x().begin(), s2.x().end()), c.x);
      if (r2 == conmin::Request::gradient) {
        s2.set_gradient(lc2.gradients.at(g2++));
      } else {
        s2.set_values(c.obj, c.g);
      }
      r2 = s2.next();
    }
  }
  EXPECT_EQ(k1, lc1.calls.size());  // 78 calls (calls.csv)
  EXPECT_EQ(k2, lc2.calls.size());  // 121 calls
}

// A NaN from the analysis stops the run: reason "analysis failed", the last good design kept.
TEST(AnalysisFailure, NaNStopsWithLastGoodDesign) {
  auto rp = reference_problem("rosen_suzuki");
  int calls = 0;
  auto inner = rp.problem.values;
  rp.problem.values = [&](std::span<const double> x, double& f, std::span<double> g) {
    inner(x, f, g);
    if (++calls == 20) f = std::numeric_limits<double>::quiet_NaN();
  };
  conmin::MinimizeSettings s;
  s.options.itmax = 40;
  const auto sum = conmin::minimize(rp.problem, rp.x0, s);
  EXPECT_EQ(sum.reason, conmin::TerminationReason::analysis_failed);
  EXPECT_EQ(sum.reason_text, "analysis failed");
  ASSERT_FALSE(sum.history.empty());
  EXPECT_EQ(sum.x, sum.history.back().x);
  EXPECT_EQ(sum.obj, sum.history.back().obj);
  EXPECT_TRUE(std::isfinite(sum.obj));
  EXPECT_LT(sum.obj, 31.0);  // below f(x0) = 31 of the manual's Example 1
}

// The reverse-communication core can give up too.
TEST(AnalysisFailure, ReverseCommunicationAbort) {
  const auto lc = load_legacy_case("hs21_fd", false);
  conmin::Solver s(lc.setup, lc.options);
  std::size_t k = 0;
  for (auto r = s.next(); r != conmin::Request::finished; r = s.next()) {
    if (k == 5) {
      s.abort();
      break;
    }
    s.set_values(lc.calls[k].obj, lc.calls[k].g);
    ++k;
  }
  EXPECT_TRUE(s.finished());
  EXPECT_EQ(s.reason(), conmin::TerminationReason::analysis_failed);
  EXPECT_EQ(s.obj(), lc.calls[0].obj);  // still the start point: -98.96 (bound-corrected x0)
  EXPECT_EQ(s.next(), conmin::Request::finished);
}

// last_good() returns a reference to the solver's record, which every iteration updates: one
// taken before the run shows the last accepted iterate at the end, with the history off too
// (HS21 by finite differences, replayed from its legacy call sequence).
TEST(AnalysisFailure, AHeldLastGoodReferenceFollowsTheRunWithoutHistory) {
  const auto lc = load_legacy_case("hs21_fd", false);
  conmin::Solver s(lc.setup, lc.options);
  s.keep_history(false);
  const conmin::IterationRecord& good = s.last_good();
  std::size_t k = 0;
  for (auto r = s.next(); r != conmin::Request::finished; r = s.next(), ++k) s.set_values(lc.calls[k].obj, lc.calls[k].g);
  ASSERT_GT(s.iteration(), 1);
  EXPECT_EQ(good.iter, s.iteration());
  EXPECT_EQ(good.x.size(), static_cast<std::size_t>(lc.setup.ndv));
  EXPECT_EQ(&good, &s.last_good());
}

// Summary of a run: Example 2 of the manual ends at OBJ 6.0066 after 11 iterations, 34 objective
// calls and 11 gradient requests, constraints 1 and 3 active (legacy-output.txt).
TEST(Summary, ManualExample2) {
  const auto lc = load_legacy_case("manual_ex2_rosen_suzuki_analytic", false);
  const auto rp = reference_problem("rosen_suzuki");
  const auto sum = conmin::minimize(rp.problem, rp.x0, settings_of(lc));
  EXPECT_EQ(sum.reason, conmin::TerminationReason::absolute_change);
  EXPECT_NEAR(sum.obj, 6.00659, 5e-6);
  EXPECT_EQ(sum.iterations, 11);
  EXPECT_EQ(sum.objective_calls, 34);
  EXPECT_EQ(sum.gradient_calls, 11);
  EXPECT_EQ(sum.gradient_requests, 11);
  EXPECT_EQ(sum.active, (std::vector<int>{0, 2}));
  EXPECT_TRUE(sum.violated.empty());
  ASSERT_EQ(sum.termination_messages.size(), 1u);
  EXPECT_EQ(sum.termination_messages[0],
            "ABS(OBJ(I)-OBJ(I-1))   LESS THAN DABFUN FOR  3 ITERATIONS");
  EXPECT_EQ(sum.history.size(), 12u);  // iterations 0..11
  EXPECT_EQ(sum.history.front().obj, 31.0);
}

// The three-bar truss ends with the lower bound of neither variable active and constraint 2
// active (legacy-output.txt of manual_ex3); LINOBJ with NFDG = 2 asks for DF only once.
TEST(Summary, ThreeBarTrussSingleGradientRequest) {
  const auto lc = load_legacy_case("manual_ex3_three_bar_truss", false);
  const auto rp = reference_problem("three_bar_truss");
  const auto sum = conmin::minimize(with_case_bounds(rp.problem, lc), rp.x0, settings_of(lc));
  EXPECT_EQ(sum.gradient_requests, 1);
  EXPECT_EQ(sum.iterations, 7);
  EXPECT_NEAR(sum.obj, 2.632813423663111, 1e-12);
  EXPECT_EQ(sum.active, (std::vector<int>{1}));
  EXPECT_TRUE(sum.active_side.empty());
}

}  // namespace
