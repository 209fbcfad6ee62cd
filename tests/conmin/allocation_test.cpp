// The legacy CONMIN allocates nothing: its caller declares every array once. The port allocates
// its work arrays when the solver is built (two blocks, conmin/src/work_arrays.hpp) and after
// that only for what grows with the run: the coroutine frames on their first use, the direction
// subproblem's B and scratch when a larger active set appears, and the last good design at
// iteration 0. Answering a request allocates nothing, and the number of allocations of a run
// does not grow with its number of requests. A replaced global operator new counts them, so
// this is a program of its own.
#include <gtest/gtest.h>

#include <conmin/conmin.hpp>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <vector>

#include "legacy_case.hpp"
#include "reference_problems.hpp"

namespace {
bool counting = false;
std::size_t allocations = 0;
}  // namespace

// The replacements pair malloc with free; GCC (12, at -O2 with the sanitizers) inlines them into
// callers and then mistakes the pair for new with free (-Wmismatched-new-delete).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  if (counting) ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace {

/// Allocations made by `f`.
template <class F>
std::size_t count_allocations(F&& f) {
  allocations = 0;
  counting = true;
  f();
  counting = false;
  return allocations;
}

struct Counts {
  std::size_t requests = 0;
  std::size_t in_next = 0;     // allocations inside Solver::next over the run
  std::size_t in_answers = 0;  // allocations inside the targets and set_* calls
};

/// Rosen-Suzuki with the settings of the manual's Example 2 (analytic gradients, NFDG = 1) and
/// `itmax` iterations, answered in place or through copies.
Counts run(int itmax, bool in_place) {
  const auto lc = conmin_test::load_legacy_case("manual_ex2_rosen_suzuki_analytic", false);
  const auto rp = conmin_test::reference_problem("rosen_suzuki");
  const auto& p = rp.problem;
  auto options = lc.options;
  options.itmax = itmax;
  options.delfun = 1e-12;  // no convergence stop: the run lasts ITMAX iterations
  options.dabfun = 1e-12;
  conmin::Solver s({p.ndv, p.ncon, rp.x0, p.lower, p.upper, p.isc}, options);
  s.keep_history(false);  // the history is a per-iteration copy by request
  const auto n = static_cast<std::size_t>(p.ndv);
  std::vector<double> g(static_cast<std::size_t>(p.ncon)), df(n), dg(g.size() * n), used;
  used.reserve(dg.size());
  Counts c;
  for (;;) {
    conmin::Request r{};
    c.in_next += count_allocations([&] { r = s.next(); });
    if (r == conmin::Request::finished) break;
    ++c.requests;
    const auto x = s.x();
    if (r == conmin::Request::evaluate) {
      double f = 0;
      p.values(x, f, g);
      c.in_answers += count_allocations([&] {
        if (!in_place) return s.set_values(f, g);
        const auto target = s.values_target();
        for (std::size_t j = 0; j < g.size(); ++j) target[j] = g[j];
        s.set_values_in_place(f);
      });
      continue;
    }
    const auto wanted = s.wanted_constraint_gradients();
    p.gradient(x, df, dg, wanted);
    used.clear();
    for (int j : wanted)
      for (std::size_t i = 0; i < n; ++i) used.push_back(dg[static_cast<std::size_t>(j) * n + i]);
    c.in_answers += count_allocations([&] {
      if (!in_place) return s.set_gradient(df, used);
      const auto dfs = s.gradient_target();
      for (std::size_t i = 0; i < n; ++i) dfs[i] = df[i];
      for (std::size_t k = 0; k < wanted.size(); ++k) {
        const auto column = s.constraint_gradient_target(k);
        for (std::size_t i = 0; i < n; ++i) column[i] = used[k * n + i];
      }
      s.set_gradient_in_place();
    });
  }
  return c;
}

TEST(Allocations, AnsweringARequestAllocatesNothing) {
  for (bool in_place : {false, true}) {
    const Counts c = run(20, in_place);
    EXPECT_GT(c.requests, 40u);
    EXPECT_EQ(c.in_answers, 0u) << (in_place ? "in place" : "copied");
  }
}

TEST(Allocations, ARunOfFourTimesTheRequestsAllocatesNoMore) {
  const Counts short_run = run(5, true);
  const Counts long_run = run(40, true);
  ASSERT_GT(long_run.requests, 4 * short_run.requests);
  EXPECT_LE(long_run.in_next, short_run.in_next + 2);  // a larger subproblem may appear later
  EXPECT_LE(long_run.in_next, 10u);
  std::printf("requests %zu / %zu, allocations in next() %zu / %zu\n", short_run.requests,
              long_run.requests, short_run.in_next, long_run.in_next);
}

}  // namespace
