// One function per bound library: each adds its classes and functions to the module propopt._core.
#pragma once

#include <conmin/conmin.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <span>
#include <string>
#include <vector>

namespace propopt_python {

/// A copy of v as a new 1-D numpy array.
inline pybind11::array_t<double> to_array(std::span<const double> v) {
  pybind11::array_t<double> a(static_cast<pybind11::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

/// conmin::Solver (reverse communication) as propopt._core.Solver.
void bind_conmin(pybind11::module_& m);

/// The Python functions of a propopt.conmin.minimize run, for the verdict after it (CONMIN's sign,
/// g <= 0): evaluate(x) -> (obj, g); supplied(x) -> (df or None, [row or None per constraint]).
struct VerdictInput {
  std::vector<std::string> variable_names;
  std::vector<double> lower, upper;       // VLB, VUB, or both empty
  pybind11::function evaluate, supplied;
  bool objective_gradient = false;        // supplied gives df
  std::vector<bool> constraint_gradient;  // supplied gives row j (NCON entries)
  std::vector<std::string> constraint_names;  // the constraint dicts' 'name', "" when none (or empty)
  std::vector<bool> linear;               // ISC > 0 per constraint (tolerance CTLMIN), or empty
};

/// result.json's {"verdict": ..., "kkt": ...} of `propopt conmin` for the solver's final point
/// (conmin_verdict.hpp of propopt_studies), as a Python dict, and "jac": the objective gradient
/// checked there (supplied, or central differences).
pybind11::object conmin_verdict(const conmin::Solver& solver, const VerdictInput& in);

/// The coupled aeroelastic analysis of the app library: Case, CoupledAnalysis (run, run_metal,
/// sweep), ply_angles and the exceptions AnalysisError, DivergenceError, NonConvergenceError.
void bind_coupled_analysis(pybind11::module_& m);

}  // namespace propopt_python
