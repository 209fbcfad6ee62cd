// The teaching verdict of `propopt conmin` (tools/conmin_lab/include/conmin_lab/verdict.hpp, library
// propopt_studies) for a Python run: the same first-order check at the final point, on the
// Python functions instead of a problem file's expressions, and the same JSON objects as
// result.json's "verdict" and "kkt" (so the words and numbers are the command line's).
#include <conmin/conmin.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "conmin_lab/verdict.hpp"

namespace py = pybind11;

namespace propopt_python {

namespace {

// `evaluate(x)` -> (obj, g) and `supplied(x)` -> (df or None, [row or None per constraint]), in
// CONMIN's sign (g <= 0), as propopt.conmin builds them from fun, jac and the constraints.
propopt::VerdictFunctions python_functions(const VerdictInput& in) {
  propopt::VerdictFunctions f;
  f.variable_names = in.variable_names;
  f.constraint_names = in.constraint_names;
  f.linear = in.linear;
  f.ncon = in.constraint_gradient.size();
  f.lower = in.lower;
  f.upper = in.upper;
  f.objective_gradient = in.objective_gradient;
  f.constraint_gradient = in.constraint_gradient;
  f.evaluate = [&in](std::span<const double> x) {
    const py::tuple out = in.evaluate(to_array(x));
    propopt::ConminEvaluation e;
    e.obj = out[0].cast<double>();
    e.g = out[1].cast<std::vector<double>>();
    return e;
  };
  f.supplied = [&in](std::span<const double> x) {
    const py::tuple out = in.supplied(to_array(x));
    propopt::SuppliedGradients s;
    if (!out[0].is_none()) s.df = out[0].cast<std::vector<double>>();
    for (const auto row : out[1].cast<py::list>())
      s.dg.push_back(row.is_none() ? std::vector<double>{} : row.cast<std::vector<double>>());
    return s;
  };
  return f;
}

}  // namespace

py::object conmin_verdict(const conmin::Solver& solver, const VerdictInput& in) {
  const auto functions = python_functions(in);
  // What the verdict reads of the run: the stop (reason, the options its sentence names) and the
  // final point (the last accepted iterate after an abort or an analysis failure).
  conmin::Summary summary;
  conmin::read_final_state(solver, summary);
  const auto verdict = propopt::conmin_verdict(functions, summary);
  // Through JSON text: the objects are result.json's, key for key and digit for digit.
  auto out = propopt::verdict_json(in.variable_names, verdict);
  out["jac"] = verdict.checked ? nlohmann::json(verdict.point.df) : nlohmann::json(nullptr);
  return py::module_::import("json").attr("loads")(out.dump());
}

}  // namespace propopt_python
