// conmin::Solver: the public reverse-communication interface over the CONMIN coroutine.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "state.hpp"

namespace conmin {

using detail::BoundedList;
using detail::State;

std::string to_string(TerminationReason reason) {
  switch (reason) {
    case TerminationReason::running:
      return "running";
    case TerminationReason::iteration_limit:
      return "iteration limit (ITER = ITMAX)";
    case TerminationReason::relative_change:
      return "converged: relative objective change below DELFUN for ITRM iterations";
    case TerminationReason::absolute_change:
      return "converged: absolute objective change below DABFUN for ITRM iterations";
    case TerminationReason::infeasible_limit:
      return "NFEASCT consecutive iterations failed to produce a feasible design";
    case TerminationReason::active_set_overflow:
      return "active and violated constraints exceed N3-1 (dimension too small)";
    case TerminationReason::unbounded_objective:
      return "unbounded: OBJ below -1e40";
    case TerminationReason::linear_unconstrained:
      return "unbounded: linear objective without constraints or bounds";
    case TerminationReason::analysis_failed:
      return "analysis failed";
    case TerminationReason::aborted:
      return "aborted by the caller";
  }
  return "unknown";
}

Solver::Solver(ProblemSetup setup, Options options, std::ostream* report)
    : state_(std::make_unique<State>(std::move(setup), std::move(options), report)) {}
Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;

Request Solver::next() {
  State& st = *state_;
  if (st.finished) return Request::finished;
  if (!st.main.valid()) {
    st.main = st.run();
  } else {
    if (!st.answered)
      throw std::invalid_argument("conmin::Solver::next: the pending request was not answered");
    // On every re-entry with IGOTO != 0: stop if OBJ <= -1e40 (unbounded).
    if (st.obj <= -1.0e+40) {
      st.main.reset();
      if (st.report.always()) {
        st.report.blank_lines(3);
        st.report.line("     CONMIN HAS ACHIEVED A SOLUTION OF OBJ LESS THAN -1.0E+40");
        st.report.line("     SOLUTION APPEARS TOABE UNBOUNDED");
        st.report.line("     OPTIMIZATION IS TERMINATED");
      }
      st.finish(TerminationReason::unbounded_objective);
      return Request::finished;
    }
  }
  if (st.main.resume()) return st.pending = st.main.request();
  st.main.reset();
  st.finished = true;
  st.pending = Request::finished;
  return Request::finished;
}

void Solver::keep_history(bool keep) { state_->record_history = keep; }

std::span<const double> Solver::x() const { return state_->caller_x(); }
bool Solver::finite_difference_point() const { return state_->infog == 1; }
std::span<const int> Solver::wanted_constraint_gradients() const { return state_->wanted; }
int Solver::finite_difference_index() const { return state_->infog == 1 ? state_->iii - 1 : -1; }

std::vector<std::vector<double>> Solver::finite_difference_points() const {
  const State& st = *state_;
  if (st.infog != 1 || st.iii != 1 || st.pending != Request::evaluate) return {};
  const auto n = static_cast<std::size_t>(st.ndv);
  std::vector<double> base(st.x.begin(), st.x.begin() + static_cast<std::ptrdiff_t>(n));
  base[0] = st.xi;  // CNMN01 has already perturbed variable 1
  auto unscaled = [&](std::vector<double> y) {
    if (st.eff.nscal != 0)
      for (std::size_t k = 0; k < n; ++k) y[k] = y[k] * st.scal[k];
    return y;
  };
  std::vector<std::vector<double>> points;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> y = base;
    double step = 0;
    st.finite_difference_step(i, base[i], y[i], step);
    points.push_back(unscaled(std::move(y)));
  }
  return points;
}

namespace {

void require_pending(const State& st, Request r, const char* function) {
  if (st.pending != r)
    throw std::invalid_argument(std::string("conmin::Solver::") + function + ": no " +
                                (r == Request::evaluate ? "evaluate" : "gradient") +
                                " request is pending");
}

/// NAC and IC for the wanted constraints whose gradients are in the columns of A, as the legacy
/// caller fills them; a list longer than A (NAC + 1 >= N3) makes CONMIN stop with NAC >= N3.
void take_constraint_gradients(State& st) {
  st.nac = 0;
  for (std::size_t k = 0; k < st.wanted.size(); ++k) {
    if (st.nac + 1 >= st.n3) {
      st.nac = st.n3;
      break;
    }
    st.ic[k] = st.wanted[k] + 1;
    ++st.nac;
  }
}

}  // namespace

void Solver::set_values(double obj, std::span<const double> g) {
  State& st = *state_;
  require_pending(st, Request::evaluate, "set_values");
  if (static_cast<int>(g.size()) != st.ncon)
    throw std::invalid_argument(
        "conmin::Solver::set_values: G must have NCON = " + std::to_string(st.ncon) + " entries");
  st.obj = obj;
  for (std::size_t j = 0; j < g.size(); ++j) st.g[j] = g[j];
  st.answered = true;
}

void Solver::set_gradient(std::span<const double> df, std::span<const double> dg) {
  State& st = *state_;
  require_pending(st, Request::gradient, "set_gradient");
  const auto n = static_cast<std::size_t>(st.ndv);
  if (df.size() != n)
    throw std::invalid_argument("conmin::Solver::set_gradient: DF must have NDV entries");
  if (st.eff.nfdg == 1) {
    if (dg.size() != st.wanted.size() * n)
      throw std::invalid_argument(
          "conmin::Solver::set_gradient: NFDG = 1 needs NDV values per wanted constraint");
  } else if (!dg.empty()) {
    throw std::invalid_argument(
        "conmin::Solver::set_gradient: constraint gradients only for NFDG = 1");
  }
  std::copy(df.begin(), df.end(), st.df.begin());
  if (st.eff.nfdg == 1) {
    // Only the columns the legacy caller could store (NAC + 1 < N3) are copied.
    const auto stored = std::min(st.wanted.size(), static_cast<std::size_t>(std::max(st.n3 - 1, 0)));
    for (std::size_t k = 0; k < stored; ++k)
      std::copy(dg.begin() + static_cast<std::ptrdiff_t>(k * n),
                dg.begin() + static_cast<std::ptrdiff_t>((k + 1) * n), &st.A(0, static_cast<int>(k)));
    take_constraint_gradients(st);
  }
  st.answered = true;
}

std::span<double> Solver::values_target() {
  State& st = *state_;
  require_pending(st, Request::evaluate, "values_target");
  return {st.g.data(), static_cast<std::size_t>(st.ncon)};
}

void Solver::set_values_in_place(double obj) {
  State& st = *state_;
  require_pending(st, Request::evaluate, "set_values_in_place");
  st.obj = obj;
  st.answered = true;
}

std::span<double> Solver::gradient_target() {
  State& st = *state_;
  require_pending(st, Request::gradient, "gradient_target");
  return {st.df.data(), static_cast<std::size_t>(st.ndv)};
}

std::span<double> Solver::constraint_gradient_target(std::size_t k) {
  State& st = *state_;
  require_pending(st, Request::gradient, "constraint_gradient_target");
  if (st.eff.nfdg != 1 || k >= st.wanted.size())
    throw std::invalid_argument(
        "conmin::Solver::constraint_gradient_target: k must index wanted_constraint_gradients()"
        " (NFDG = 1)");
  return {&st.A(0, static_cast<int>(k)), static_cast<std::size_t>(st.ndv)};
}

void Solver::set_gradient_in_place() {
  State& st = *state_;
  require_pending(st, Request::gradient, "set_gradient_in_place");
  if (st.eff.nfdg == 1) take_constraint_gradients(st);
  st.answered = true;
}

void Solver::abort(TerminationReason reason) {
  State& st = *state_;
  if (st.finished) return;
  st.main.reset();
  // The last accepted iterate becomes the final design.
  const auto& good = st.last_good;
  for (std::size_t i = 0; i < good.x.size(); ++i)
    st.x[i] = st.eff.nscal == 0 ? good.x[i] : good.x[i] / st.scal[i];
  st.obj = good.obj;
  for (std::size_t j = 0; j < good.g.size(); ++j) st.g[j] = good.g[j];
  if (good.x.empty()) st.obj = std::nan("");
  st.finish(reason);
  if (!good.x.empty()) std::copy(good.x.begin(), good.x.end(), st.x_out.begin());
}

bool Solver::finished() const { return state_->finished; }
ResumePoint Solver::resume_point() const { return state_->igoto; }
TerminationReason Solver::reason() const { return state_->reason; }

std::vector<std::string> Solver::termination_messages() const {
  const State& st = *state_;
  std::vector<std::string> out;
  if (!st.finished) return out;
  if (st.reason == TerminationReason::linear_unconstrained) return out;
  if (st.iter >= st.eff.itmax) out.emplace_back("ITER EQUALS ITMAX");
  if (st.nfeas >= st.nfeasct)
    out.emplace_back("NFEASCT CONSECUTIVE ITERATIONS FAILED TO PRODUCE A   FEASIBLE DESIGN");
  if (st.iobj >= st.eff.itrm)
    out.push_back("ABS(1-OBJ(I-1)/OBJ(I)) LESS THAN DELFUN FOR" +
                  detail::fortran_i(st.eff.itrm, 3) + " ITERATIONS");
  if (st.kobj >= st.eff.itrm)
    out.push_back("ABS(OBJ(I)-OBJ(I-1))   LESS THAN DABFUN FOR" +
                  detail::fortran_i(st.eff.itrm, 3) + " ITERATIONS");
  return out;
}

double Solver::obj() const { return state_->obj; }
std::span<const double> Solver::g() const {
  return std::span<const double>(state_->g.data(), static_cast<std::size_t>(state_->ncon));
}
int Solver::iteration() const { return state_->iter; }
int Solver::objective_calls() const { return state_->ncal[0]; }
int Solver::gradient_calls() const { return state_->ncal[1]; }
const std::vector<IterationRecord>& Solver::history() const { return state_->history; }
const IterationRecord& Solver::last_good() const { return state_->last_good; }

namespace {
std::vector<int> zero_based(const BoundedList<int>& one_based) {
  std::vector<int> out;
  for (int j : one_based) out.push_back(j - 1);
  return out;
}
}  // namespace

std::vector<int> Solver::active_constraints() const { return zero_based(state_->final_active); }
std::vector<int> Solver::violated_constraints() const { return zero_based(state_->final_violated); }
std::vector<int> Solver::active_side_constraints() const {
  return {state_->final_side.begin(), state_->final_side.end()};
}
const Options& Solver::effective_options() const { return state_->eff; }
// The run notes substitutions without allocating; the records are built here, on the first call
// after a new note, so this reader (unlike the others) must not run on two threads at once.
const std::vector<Substitution>& Solver::substitutions() const {
  return state_->substitution_list();
}

}  // namespace conmin
