// propopt._core.Solver: conmin::Solver (the reverse-communication CONMIN) for Python. The legacy
// printed report is collected in a string; arrays come back as numpy copies; indices are 0-based.
// Requests and termination reasons are strings so that the Python side needs no enum types.
#include <conmin/conmin.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"

namespace py = pybind11;

namespace propopt_python {

namespace {

const char* request_name(conmin::Request r) {
  switch (r) {
    case conmin::Request::evaluate:
      return "evaluate";
    case conmin::Request::gradient:
      return "gradient";
    case conmin::Request::finished:
      break;
  }
  return "finished";
}

// The TerminationReason enumerators by name (the Python result's `termination`).
const std::vector<std::pair<conmin::TerminationReason, const char*>>& reason_names() {
  using R = conmin::TerminationReason;
  static const std::vector<std::pair<R, const char*>> names = {
      {R::running, "running"},
      {R::iteration_limit, "iteration_limit"},
      {R::relative_change, "relative_change"},
      {R::absolute_change, "absolute_change"},
      {R::infeasible_limit, "infeasible_limit"},
      {R::active_set_overflow, "active_set_overflow"},
      {R::unbounded_objective, "unbounded_objective"},
      {R::linear_unconstrained, "linear_unconstrained"},
      {R::analysis_failed, "analysis_failed"},
      {R::aborted, "aborted"}};
  return names;
}

std::string reason_name(conmin::TerminationReason r) {
  for (const auto& [reason, name] : reason_names())
    if (reason == r) return name;
  return "unknown";
}

conmin::TerminationReason reason_from_name(const std::string& name) {
  for (const auto& [reason, n] : reason_names())
    if (name == n) return reason;
  throw std::invalid_argument("abort: reason must be \"analysis_failed\" or \"aborted\", got \"" +
                              name + "\"");
}

py::dict iteration_dict(const conmin::IterationRecord& r) {
  py::dict d;
  d["iter"] = r.iter;
  d["obj"] = r.obj;
  d["x"] = to_array(r.x);
  d["g"] = to_array(r.g);
  d["alpha"] = r.alpha;
  d["active"] = r.active;
  d["violated"] = r.violated;
  d["objective_calls"] = r.objective_calls;
  return d;
}

// CONMIN options from (legacy name, value) pairs, the constants mode and SCAL.
conmin::Options make_options(const std::vector<std::pair<std::string, double>>& numeric,
                             const std::string& constants, const std::vector<double>& scal) {
  conmin::Options o;
  for (const auto& [name, value] : numeric) conmin::set_by_name(o, name, value);
  if (!constants.empty()) conmin::set_constants_by_name(o, constants);
  o.scal = scal;
  return o;
}

// The solver together with the stream its legacy report goes to (declared first: it must
// outlive the solver, which writes its final print on finishing).
class BoundSolver {
 public:
  BoundSolver(std::vector<double> x0, int ncon, std::vector<double> lower,
              std::vector<double> upper, std::vector<int> isc,
              const std::vector<std::pair<std::string, double>>& numeric,
              const std::string& constants, const std::vector<double>& scal)
      : report_(std::make_unique<std::ostringstream>()),
        solver_(setup(std::move(x0), ncon, std::move(lower), std::move(upper), std::move(isc)),
                make_options(numeric, constants, scal), report_.get()),
        ncon_(ncon) {}

  conmin::Solver& solver() { return solver_; }
  const conmin::Solver& solver() const { return solver_; }
  std::string report() const { return report_->str(); }
  int ncon() const { return ncon_; }

 private:
  static conmin::ProblemSetup setup(std::vector<double> x0, int ncon, std::vector<double> lower,
                                    std::vector<double> upper, std::vector<int> isc) {
    conmin::ProblemSetup s;
    s.ndv = static_cast<int>(x0.size());
    s.ncon = ncon;
    s.x0 = std::move(x0);
    s.lower = std::move(lower);
    s.upper = std::move(upper);
    s.isc = std::move(isc);
    return s;
  }

  std::unique_ptr<std::ostringstream> report_;
  conmin::Solver solver_;
  int ncon_ = 0;
};

py::dict options_dict(const conmin::Options& o) {
  py::dict d;
  for (const auto& name : conmin::option_names()) {
    const double v = conmin::get_by_name(o, name);
    if (name == "CONSTANTS")
      d[py::str(name)] = v == 0 ? "legacy" : "double";
    else
      d[py::str(name)] = v;
  }
  if (!o.scal.empty()) d["SCAL"] = to_array(o.scal);
  return d;
}

}  // namespace

// history[first:] as Python dicts: the callback loop converts only the iterations it has not seen.
static py::list history_from(const BoundSolver& s, std::size_t first) {
  py::list out;
  const auto& history = s.solver().history();
  for (std::size_t k = first; k < history.size(); ++k) out.append(iteration_dict(history[k]));
  return out;
}

void bind_conmin(py::module_& m) {
  py::class_<BoundSolver>(m, "Solver",
                          "conmin::Solver, the reverse-communication CONMIN (constraints g <= 0)")
      .def(py::init<std::vector<double>, int, std::vector<double>, std::vector<double>,
                    std::vector<int>, const std::vector<std::pair<std::string, double>>&,
                    const std::string&, const std::vector<double>&>(),
           py::arg("x0"), py::arg("ncon"), py::arg("lower"), py::arg("upper"), py::arg("isc"),
           py::arg("options"), py::arg("constants"), py::arg("scal"))
      .def("next", [](BoundSolver& s) { return request_name(s.solver().next()); })
      .def_property_readonly("x", [](const BoundSolver& s) { return to_array(s.solver().x()); })
      .def_property_readonly("finite_difference_point",
                             [](const BoundSolver& s) { return s.solver().finite_difference_point(); })
      .def_property_readonly("finite_difference_index",
                             [](const BoundSolver& s) { return s.solver().finite_difference_index(); })
      .def_property_readonly("wanted_constraint_gradients",
                             [](const BoundSolver& s) {
                               const auto w = s.solver().wanted_constraint_gradients();
                               return std::vector<int>(w.begin(), w.end());
                             })
      .def("set_values",
           [](BoundSolver& s, double obj, const std::vector<double>& g) {
             s.solver().set_values(obj, g);
           },
           py::arg("obj"), py::arg("g"))
      .def("set_gradient",
           [](BoundSolver& s, const std::vector<double>& df, const std::vector<double>& dg) {
             s.solver().set_gradient(df, dg);
           },
           py::arg("df"), py::arg("dg"))
      .def("abort",
           [](BoundSolver& s, const std::string& reason) {
             s.solver().abort(reason_from_name(reason));
           },
           py::arg("reason"))
      .def_property_readonly("finished", [](const BoundSolver& s) { return s.solver().finished(); })
      .def_property_readonly("reason",
                             [](const BoundSolver& s) { return reason_name(s.solver().reason()); })
      .def_property_readonly("stop",
                             [](const BoundSolver& s) {
                               conmin::Summary summary;
                               conmin::read_final_state(s.solver(), summary);
                               return conmin::stop_sentence(summary, conmin::VerdictKind::not_checked);
                             },
                             "the stop in plain words before any verdict (conmin::stop_sentence)")
      .def_property_readonly("reason_text",
                             [](const BoundSolver& s) { return conmin::to_string(s.solver().reason()); })
      .def_property_readonly("termination_messages",
                             [](const BoundSolver& s) { return s.solver().termination_messages(); })
      .def_property_readonly("obj", [](const BoundSolver& s) { return s.solver().obj(); })
      .def_property_readonly("g", [](const BoundSolver& s) { return to_array(s.solver().g()); })
      .def_property_readonly("ncon", &BoundSolver::ncon)
      .def_property_readonly("iteration", [](const BoundSolver& s) { return s.solver().iteration(); })
      .def_property_readonly("objective_calls",
                             [](const BoundSolver& s) { return s.solver().objective_calls(); })
      .def_property_readonly("gradient_calls",
                             [](const BoundSolver& s) { return s.solver().gradient_calls(); })
      .def_property_readonly("history_length",
                             [](const BoundSolver& s) { return s.solver().history().size(); })
      .def_property_readonly("history", [](const BoundSolver& s) { return history_from(s, 0); })
      .def("history_from", &history_from, py::arg("first"),
           "the records of the completed iterations from index `first` on (history[first:])")
      .def_property_readonly("last_good",
                             [](const BoundSolver& s) { return iteration_dict(s.solver().last_good()); })
      .def_property_readonly("active_constraints",
                             [](const BoundSolver& s) { return s.solver().active_constraints(); })
      .def_property_readonly("violated_constraints",
                             [](const BoundSolver& s) { return s.solver().violated_constraints(); })
      .def_property_readonly("active_side_constraints",
                             [](const BoundSolver& s) { return s.solver().active_side_constraints(); })
      .def_property_readonly("effective_options",
                             [](const BoundSolver& s) { return options_dict(s.solver().effective_options()); })
      .def_property_readonly("substitutions",
                             [](const BoundSolver& s) {
                               py::list out;
                               for (const auto& sub : s.solver().substitutions()) {
                                 py::dict d;
                                 d["name"] = sub.name;
                                 d["given"] = sub.given;
                                 d["used"] = sub.used;
                                 d["rule"] = sub.rule;
                                 out.append(d);
                               }
                               return out;
                             })
      .def_property_readonly("report", &BoundSolver::report)
      .def("verdict",
           [](const BoundSolver& s, std::vector<std::string> names, std::vector<double> lower,
              std::vector<double> upper, py::function evaluate, py::function supplied,
              bool objective_gradient, std::vector<bool> constraint_gradient,
              std::vector<std::string> constraint_names, std::vector<bool> linear) {
             return conmin_verdict(s.solver(), {std::move(names), std::move(lower), std::move(upper),
                                                std::move(evaluate), std::move(supplied),
                                                objective_gradient, std::move(constraint_gradient),
                                                std::move(constraint_names), std::move(linear)});
           },
           py::arg("names"), py::arg("lower"), py::arg("upper"), py::arg("evaluate"),
           py::arg("supplied"), py::arg("objective_gradient"), py::arg("constraint_gradient"),
           py::arg("constraint_names") = std::vector<std::string>{}, py::arg("linear") = std::vector<bool>{},
           "propopt conmin's verdict and kkt objects at the final point (bindings.hpp)");

  m.attr("OPTION_NAMES") = conmin::option_names();
}

}  // namespace propopt_python
