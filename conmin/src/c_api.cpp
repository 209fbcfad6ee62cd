// The C interface (conmin/conmin_c.h) over conmin::Solver (reverse communication) and
// conmin::minimize (callbacks). C++ exceptions never cross it: they become CONMIN_ERROR and a
// message in conmin_error().
#include <conmin/conmin_c.h>

#include <cmath>
#include <conmin/minimize.hpp>
#include <conmin/solver.hpp>
#include <exception>
#include <limits>
#include <memory>
#include <new>
#include <optional>
#include <ostream>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "line_buffer.hpp"

struct conmin_solver {
  int ndv = 0, ncon = 0;
  conmin::ProblemSetup setup;
  conmin::Options options;
  conmin_report_fn report_fn = nullptr;
  void* report_user = nullptr;
  std::unique_ptr<conmin::detail::LineBuffer> report_buffer;
  std::unique_ptr<std::ostream> report;
  std::unique_ptr<conmin::Solver> solver;   // reverse communication
  std::optional<conmin::Summary> summary;  // callback form, after the run
  mutable std::string error;        // conmin_get_option() on a const solver sets it too
  mutable std::string reason_text;  // conmin_reason_text() storage
  bool started = false;
  std::optional<conmin::Summary> checked;  // conmin_check(): the final state and its verdict
  mutable std::string stop_text;           // conmin_stop_text() storage
};

namespace {

static_assert(static_cast<int>(conmin::TerminationReason::aborted) == CONMIN_ABORTED &&
                  static_cast<int>(conmin::TerminationReason::iteration_limit) ==
                      CONMIN_ITERATION_LIMIT,
              "the C reason codes follow conmin::TerminationReason");

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

conmin_status fail(const conmin_solver* s, const std::string& message) {
  s->error = message;
  return CONMIN_ERROR;
}

/// The message of an exception of the C++ library in C terms: "conmin::Solver::set_values: ..."
/// names conmin_set_values, "Problem.gradient" the gradient callback; any other message gets the
/// C function's name in front.
std::string c_message(const char* function, std::string what) {
  const std::string solver = "conmin::Solver::";
  if (what.rfind(solver, 0) == 0) return "conmin_" + what.substr(solver.size());
  using Rename = std::pair<std::string, std::string>;
  for (const auto& [cxx, c] : {Rename{"Problem.values (the analysis)", "values (the values callback)"},
                               Rename{"Problem.gradient", "gradient (the gradient callback)"}})
    if (const auto at = what.find(cxx); at != std::string::npos) what.replace(at, cxx.size(), c);
  return std::string(function) + ": " + what;
}

/// Runs `body` for the C function `function`: conmin_error() is cleared, and an exception
/// becomes CONMIN_ERROR with its message in C terms.
template <class Body>
conmin_status guarded(conmin_solver* s, const char* function, Body&& body) {
  if (s == nullptr) return CONMIN_ERROR;
  s->error.clear();
  try {
    return body();
  } catch (const std::exception& e) {
    return fail(s, c_message(function, e.what()));
  }
}

conmin_status require_setup_phase(conmin_solver* s, const char* what) {
  if (s->started)
    return fail(s, std::string(what) + ": the run has started; set it before conmin_next()");
  return CONMIN_OK;
}

std::ostream* report_stream(conmin_solver* s) {
  if (s->report_fn == nullptr) return nullptr;
  s->report_buffer = std::make_unique<conmin::detail::LineBuffer>(
      [fn = s->report_fn, user = s->report_user](std::string_view line) {
        const std::string text(line);
        fn(text.c_str(), user);
      });
  s->report = std::make_unique<std::ostream>(s->report_buffer.get());
  return s->report.get();
}

void flush_report(conmin_solver* s) {
  if (s->report_buffer) s->report_buffer->flush_line();
}

conmin_status request_code(conmin::Request r) {
  switch (r) {
    case conmin::Request::evaluate:
      return CONMIN_EVALUATE;
    case conmin::Request::gradient:
      return CONMIN_GRADIENT;
    case conmin::Request::finished:
      break;
  }
  return CONMIN_FINISHED;
}

/// The C callbacks as conmin's (a failing callback hands back a NaN, which minimize() turns into
/// analysis_failed with the last good design, and the verdict into "not checked").
conmin::Problem callback_problem(const conmin_solver* s, conmin_values_fn values, conmin_gradient_fn gradient,
                                 void* user) {
  conmin::Problem p;
  p.ndv = s->ndv;
  p.ncon = s->ncon;
  p.lower = s->setup.lower;
  p.upper = s->setup.upper;
  p.isc = s->setup.isc;
  p.values = [values, user](std::span<const double> x, double& obj, std::span<double> g) {
    if (values(x.data(), &obj, g.data(), user) != 0) obj = nan_value;
  };
  if (gradient != nullptr)
    p.gradient = [gradient, user](std::span<const double> x, std::span<double> df,
                                  std::span<double> dg, std::span<const int> wanted) {
      if (gradient(x.data(), df.data(), dg.data(), wanted.data(),
                   static_cast<int>(wanted.size()), user) != 0)
        df[0] = nan_value;
    };
  return p;
}

}  // namespace

extern "C" {

const char* conmin_version(void) { return CONMIN_VERSION_STRING; }

conmin_solver* conmin_create(int ndv, int ncon) {
  if (ndv < 1 || ncon < 0) return nullptr;
  auto* s = new (std::nothrow) conmin_solver;
  if (s == nullptr) return nullptr;
  s->ndv = ndv;
  s->ncon = ncon;
  s->setup.ndv = ndv;
  s->setup.ncon = ncon;
  s->setup.x0.assign(static_cast<std::size_t>(ndv), 0.0);
  return s;
}

void conmin_destroy(conmin_solver* s) { delete s; }

int conmin_ndv(const conmin_solver* s) { return s == nullptr ? 0 : s->ndv; }

int conmin_ncon(const conmin_solver* s) { return s == nullptr ? 0 : s->ncon; }

conmin_status conmin_set_start(conmin_solver* s, const double* x0) {
  return guarded(s, "conmin_set_start", [&]() -> conmin_status {
    if (conmin_status e = require_setup_phase(s, "conmin_set_start")) return e;
    if (x0 == nullptr)
      return fail(s, "conmin_set_start: x0 (the start point, NDV values) must not be NULL");
    s->setup.x0.assign(x0, x0 + s->ndv);
    return CONMIN_OK;
  });
}

conmin_status conmin_set_bounds(conmin_solver* s, const double* vlb, const double* vub) {
  return guarded(s, "conmin_set_bounds", [&]() -> conmin_status {
    if (conmin_status e = require_setup_phase(s, "conmin_set_bounds")) return e;
    if ((vlb == nullptr) != (vub == nullptr))
      return fail(s, "conmin_set_bounds: vlb and vub must both be given or both be NULL");
    s->setup.lower.clear();
    s->setup.upper.clear();
    if (vlb != nullptr) {
      s->setup.lower.assign(vlb, vlb + s->ndv);
      s->setup.upper.assign(vub, vub + s->ndv);
    }
    return CONMIN_OK;
  });
}

conmin_status conmin_set_linear(conmin_solver* s, const int* isc) {
  return guarded(s, "conmin_set_linear", [&]() -> conmin_status {
    if (conmin_status e = require_setup_phase(s, "conmin_set_linear")) return e;
    s->setup.isc.clear();
    if (isc != nullptr) s->setup.isc.assign(isc, isc + s->ncon);
    return CONMIN_OK;
  });
}

conmin_status conmin_set_scaling(conmin_solver* s, const double* scal) {
  return guarded(s, "conmin_set_scaling", [&]() -> conmin_status {
    if (conmin_status e = require_setup_phase(s, "conmin_set_scaling")) return e;
    s->options.scal.clear();
    if (scal != nullptr) s->options.scal.assign(scal, scal + s->ndv);
    return CONMIN_OK;
  });
}

conmin_status conmin_set_option(conmin_solver* s, const char* name, double value) {
  return guarded(s, "conmin_set_option", [&]() -> conmin_status {
    if (conmin_status e = require_setup_phase(s, "conmin_set_option")) return e;
    if (name == nullptr) return fail(s, "conmin_set_option: name must not be NULL");
    conmin::Options changed = s->options;
    conmin::set_by_name(changed, name, value);
    conmin::check_controls(changed);
    s->options = std::move(changed);
    return CONMIN_OK;
  });
}

double conmin_get_option(const conmin_solver* s, const char* name) {
  if (s == nullptr) return nan_value;
  s->error.clear();
  if (name == nullptr) {
    fail(s, "conmin_get_option: name must not be NULL");
    return nan_value;
  }
  try {
    if (s->solver) return conmin::get_by_name(s->solver->effective_options(), name);
    if (s->summary) return conmin::get_by_name(s->summary->effective_options, name);
    return conmin::get_by_name(s->options, name);
  } catch (const std::exception& e) {
    fail(s, c_message("conmin_get_option", e.what()));
    return nan_value;
  }
}

conmin_status conmin_set_report(conmin_solver* s, conmin_report_fn report, void* user) {
  return guarded(s, "conmin_set_report", [&]() -> conmin_status {
    if (conmin_status e = require_setup_phase(s, "conmin_set_report")) return e;
    s->report_fn = report;
    s->report_user = user;
    return CONMIN_OK;
  });
}

conmin_status conmin_next(conmin_solver* s) {
  return guarded(s, "conmin_next", [&]() -> conmin_status {
    if (s->summary) return fail(s, "conmin_next: this solver ran with conmin_minimize()");
    if (!s->solver) {
      s->started = true;
      s->solver = std::make_unique<conmin::Solver>(s->setup, s->options, report_stream(s));
    }
    const conmin_status code = request_code(s->solver->next());
    if (code == CONMIN_FINISHED) flush_report(s);
    return code;
  });
}

const double* conmin_x(const conmin_solver* s) {
  if (s == nullptr) return nullptr;
  if (s->summary) return s->summary->x.data();
  if (s->solver) return s->solver->x().data();
  return s->setup.x0.data();
}

int conmin_finite_difference_point(const conmin_solver* s) {
  return s != nullptr && s->solver && s->solver->finite_difference_point() ? 1 : 0;
}

int conmin_wanted_count(const conmin_solver* s) {
  if (s == nullptr || !s->solver) return 0;
  return static_cast<int>(s->solver->wanted_constraint_gradients().size());
}

const int* conmin_wanted(const conmin_solver* s) {
  if (s == nullptr || !s->solver) return nullptr;
  return s->solver->wanted_constraint_gradients().data();
}

conmin_status conmin_set_values(conmin_solver* s, double obj, const double* g) {
  return guarded(s, "conmin_set_values", [&]() -> conmin_status {
    if (!s->solver) return fail(s, "conmin_set_values: call conmin_next() first");
    if (g == nullptr && s->ncon > 0)
      return fail(s, "conmin_set_values: g must hold NCON = " + std::to_string(s->ncon) +
                         " values, not be NULL");
    s->solver->set_values(obj, std::span<const double>(g, static_cast<std::size_t>(s->ncon)));
    return CONMIN_OK;
  });
}

conmin_status conmin_set_gradient(conmin_solver* s, const double* df, const double* dg) {
  return guarded(s, "conmin_set_gradient", [&]() -> conmin_status {
    if (!s->solver) return fail(s, "conmin_set_gradient: call conmin_next() first");
    if (df == nullptr) return fail(s, "conmin_set_gradient: df must hold NDV values, not be NULL");
    const auto n = static_cast<std::size_t>(s->ndv);
    const std::size_t wanted = s->solver->wanted_constraint_gradients().size();
    if (dg == nullptr && wanted > 0)
      return fail(s, "conmin_set_gradient: dg must hold NDV values per wanted constraint (" +
                         std::to_string(wanted) + " wanted)");
    const bool analytic_constraints = s->solver->effective_options().nfdg == 1;
    s->solver->set_gradient(std::span<const double>(df, n),
                            analytic_constraints && dg != nullptr
                                ? std::span<const double>(dg, wanted * n)
                                : std::span<const double>());
    return CONMIN_OK;
  });
}

conmin_status conmin_minimize(conmin_solver* s, conmin_values_fn values, conmin_gradient_fn gradient,
                    void* user) {
  return guarded(s, "conmin_minimize", [&]() -> conmin_status {
    if (s->started) return fail(s, "conmin_minimize: this solver has already run");
    if (values == nullptr) return fail(s, "conmin_minimize: values (the values callback) must not be NULL");
    if (gradient == nullptr && s->options.nfdg != 0)
      return fail(s, "conmin_minimize: gradient (the gradient callback) must not be NULL when NFDG = " +
                         std::to_string(s->options.nfdg));
    s->started = true;
    const conmin::Problem p = callback_problem(s, values, gradient, user);
    conmin::MinimizeSettings settings;
    settings.options = s->options;
    settings.report = report_stream(s);
    s->summary = conmin::minimize(p, s->setup.x0, settings);
    flush_report(s);
    return CONMIN_FINISHED;
  });
}

double conmin_obj(const conmin_solver* s) {
  if (s == nullptr) return nan_value;
  if (s->summary) return s->summary->obj;
  return s->solver ? s->solver->obj() : nan_value;
}

const double* conmin_g(const conmin_solver* s) {
  if (s == nullptr) return nullptr;
  if (s->summary) return s->summary->g.data();
  return s->solver ? s->solver->g().data() : nullptr;
}

int conmin_iterations(const conmin_solver* s) {
  if (s == nullptr) return 0;
  if (s->summary) return s->summary->iterations;
  return s->solver ? s->solver->iteration() : 0;
}

int conmin_objective_calls(const conmin_solver* s) {
  if (s == nullptr) return 0;
  if (s->summary) return s->summary->objective_calls;
  return s->solver ? s->solver->objective_calls() : 0;
}

int conmin_gradient_calls(const conmin_solver* s) {
  if (s == nullptr) return 0;
  if (s->summary) return s->summary->gradient_calls;
  return s->solver ? s->solver->gradient_calls() : 0;
}

conmin_termination conmin_reason(const conmin_solver* s) {
  if (s == nullptr) return CONMIN_RUNNING;
  if (s->summary) return static_cast<conmin_termination>(s->summary->reason);
  return s->solver ? static_cast<conmin_termination>(s->solver->reason()) : CONMIN_RUNNING;
}

const char* conmin_reason_text(const conmin_solver* s) {
  if (s == nullptr) return "";
  s->reason_text = conmin::to_string(static_cast<conmin::TerminationReason>(conmin_reason(s)));
  return s->reason_text.c_str();
}

const char* conmin_error(const conmin_solver* s) { return s == nullptr ? "" : s->error.c_str(); }

/* ---- the verdict: one rule for success (conmin::Summary::success) ---- */

conmin_status conmin_check(conmin_solver* s, conmin_values_fn values, conmin_gradient_fn gradient, void* user) {
  return guarded(s, "conmin_check", [&]() -> conmin_status {
    if (values == nullptr) return fail(s, "conmin_check: values (the values callback) must not be NULL");
    conmin::Summary final_state;
    if (s->summary)
      final_state = *s->summary;
    else if (s->solver && s->solver->finished())
      conmin::read_final_state(*s->solver, final_state);
    else
      return fail(s, "conmin_check: the run has not finished (call it after CONMIN_FINISHED)");
    conmin::check_final_point(callback_problem(s, values, gradient, user), final_state);
    s->checked = std::move(final_state);
    return CONMIN_OK;
  });
}

int conmin_success(const conmin_solver* s) { return s != nullptr && s->checked && s->checked->success() ? 1 : 0; }

const char* conmin_stop_text(const conmin_solver* s) {
  if (s == nullptr) return "";
  conmin::Summary state;
  if (s->checked)
    state = *s->checked;
  else if (s->summary)
    state = *s->summary;
  else if (s->solver)
    conmin::read_final_state(*s->solver, state);
  if (state.reason == conmin::TerminationReason::running) return "";
  s->stop_text = conmin::stop_sentence(state, state.verdict.kind);
  return s->stop_text.c_str();
}

const char* conmin_verdict_text(const conmin_solver* s) {
  if (s == nullptr) return "";
  return s->checked ? s->checked->verdict.text.c_str() : "not checked (conmin_check)";
}

}  // extern "C"
