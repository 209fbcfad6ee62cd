// propopt._core.Case / CoupledAnalysis / ply_angles / the analysis exceptions: the coupled
// aeroelastic analysis of the app library for Python. Results come back as dicts of plain values
// and lists (python/propopt/analysis.py makes numpy arrays of them). The analysis itself runs
// without the GIL: it calls no Python.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "propopt/base/errors.hpp"
#include "propopt/case_formats/case_overrides.hpp"
#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/coupling/case.hpp"
#include "propopt/coupling/laminate_spec.hpp"
#include "propopt/studies/sweep/sweep.hpp"

namespace py = pybind11;

namespace propopt_python {

namespace {

py::dict result_dict(const propopt::CoupledResult& r) {
  py::dict d;
  d["CT"] = r.CT;
  d["CP"] = r.CP;
  d["eta"] = r.eta;
  d["eta_meaningful"] = r.eta_meaningful;
  d["CT_rigid"] = r.CT_rigid;
  d["CP_rigid"] = r.CP_rigid;
  d["eta_rigid"] = r.eta_rigid;
  d["converged"] = r.converged;
  d["passes"] = r.passes;
  d["tip_twist_deg"] = r.tip_twist_deg;
  d["tip_deflection_m"] = r.tip_deflection_m;
  d["thrust_N"] = r.thrust_N;
  d["power_W"] = r.power_W;
  d["loop_gain"] = r.loop_gain;
  d["ply_angles_deg"] = r.ply_angles_deg;
  d["J"] = r.op.J;
  d["beta75"] = r.op.beta75_deg;
  d["r_over_R"] = r.r_over_R;
  d["twist_deg"] = r.twist_deg;
  d["deflection_m"] = r.deflection_m;
  return d;
}

// The sweep's rows as columns: those of sweep.csv (sweep.hpp) and the error text of each row.
py::dict sweep_columns(const propopt::SweepResult& s) {
  using Row = propopt::SweepRow;
  static const std::pair<const char*, double (*)(const Row&)> numbers[] = {
      {"theta_deg", [](const Row& r) { return r.theta_deg; }},
      {"J", [](const Row& r) { return r.J; }},
      {"beta75_deg", [](const Row& r) { return r.beta75_deg; }},
      {"CT", [](const Row& r) { return r.composite.CT; }},
      {"CP", [](const Row& r) { return r.composite.CP; }},
      {"eta", [](const Row& r) { return r.composite.eta; }},
      {"tip_twist_deg", [](const Row& r) { return r.composite.tip_twist_deg; }},
      {"CT_metal", [](const Row& r) { return r.metal.CT; }},
      {"CP_metal", [](const Row& r) { return r.metal.CP; }},
      {"eta_metal", [](const Row& r) { return r.metal.eta; }},
      {"tip_twist_metal_deg", [](const Row& r) { return r.metal.tip_twist_deg; }},
      {"CT_rigid", [](const Row& r) { return r.composite.CT_rigid; }},
      {"CP_rigid", [](const Row& r) { return r.composite.CP_rigid; }},
      {"eta_rigid", [](const Row& r) { return r.composite.eta_rigid; }}};
  py::dict d;
  for (const auto& [name, value] : numbers) {
    std::vector<double> column;
    for (const auto& row : s.rows) column.push_back(value(row));
    d[name] = column;
  }
  std::vector<bool> converged;
  std::vector<int> passes;
  std::vector<std::string> error;
  for (const auto& row : s.rows) {
    converged.push_back(row.converged);
    passes.push_back(row.composite.passes);
    error.push_back(row.error);
  }
  d["converged"] = converged;
  d["passes"] = passes;
  d["error"] = error;
  return d;
}

propopt::Case load(const std::string& path, std::optional<std::string> laminate,
                   std::optional<double> rpm, std::optional<double> chord_scale) {
  propopt::CaseOverrides o;
  o.override_origin = "load_case(laminate, rpm, chord_scale)";
  o.case_file = path;
  o.laminate = std::move(laminate);
  o.rpm = rpm;
  o.chord_scale = chord_scale;
  return o.load();
}

}  // namespace

void bind_coupled_analysis(py::module_& m) {
  // Exception classes: AnalysisError (RuntimeError) with DivergenceError and NonConvergenceError
  // below it; InputError (bad input, including NoThrustError) is ValueError. The handles are
  // released on purpose: they live as long as the interpreter (no decref after finalization).
  static PyObject* analysis_error =
      py::exception<propopt::AnalysisError>(m, "AnalysisError", PyExc_RuntimeError).release().ptr();
  static PyObject* divergence =
      py::exception<propopt::DivergenceError>(m, "DivergenceError", analysis_error).release().ptr();
  static PyObject* nonconvergence =
      py::exception<propopt::NonConvergenceError>(m, "NonConvergenceError", analysis_error)
          .release()
          .ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const propopt::DivergenceError& e) {
      PyErr_SetString(divergence, e.what());
    } catch (const propopt::NonConvergenceError& e) {
      PyErr_SetString(nonconvergence, e.what());
    } catch (const propopt::AnalysisError& e) {
      PyErr_SetString(analysis_error, e.what());
    } catch (const propopt::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  py::class_<propopt::Case>(m, "Case", "a case file of the coupled analysis, with its overrides")
      .def(py::init(&load), py::arg("path"), py::arg("laminate"), py::arg("rpm"),
           py::arg("chord_scale"))
      .def_property_readonly("file", [](const propopt::Case& c) { return c.file.string(); })
      .def_property_readonly("laminate", [](const propopt::Case& c) { return c.laminate.text; })
      .def_property_readonly("laminate_variables",
                             [](const propopt::Case& c) { return c.laminate.variables; })
      .def_property_readonly("laminate_values", [](const propopt::Case& c) { return c.laminate_values; })
      .def_property_readonly("J", [](const propopt::Case& c) { return c.default_condition().J; })
      .def_property_readonly("beta75",
                             [](const propopt::Case& c) { return c.default_condition().beta75_deg; })
      .def_property_readonly("rpm", [](const propopt::Case& c) { return c.operating.rpm; })
      .def_property_readonly("diameter", [](const propopt::Case& c) { return c.propeller.diameter; });

  py::class_<propopt::CoupledAnalysis>(m, "CoupledAnalysis", "the coupled analysis set up for a case")
      .def(py::init<const propopt::Case&>(), py::arg("case"), py::keep_alive<1, 2>())
      .def("run",
           [](const propopt::CoupledAnalysis& a, const std::vector<double>& plies, double J,
              double beta75, bool zero_coupling) {
             propopt::CoupledResult r;
             {
               py::gil_scoped_release unlocked;
               r = a.run(plies, {J, beta75}, propopt::RunOptions{zero_coupling});
             }
             return result_dict(r);
           },
           py::arg("plies"), py::arg("J"), py::arg("beta75"), py::arg("zero_coupling"))
      .def("run_metal",
           [](const propopt::CoupledAnalysis& a, double J, double beta75) {
             propopt::CoupledResult r;
             {
               py::gil_scoped_release unlocked;
               r = a.run_metal({J, beta75});
             }
             return result_dict(r);
           },
           py::arg("J"), py::arg("beta75"))
      .def("sweep",
           [](const propopt::CoupledAnalysis& a, const std::string& laminate,
              const std::vector<double>& theta, const std::vector<double>& J,
              const std::vector<double>& beta75, bool keep_going, int threads) {
             propopt::SweepSpec spec;
             spec.laminate = laminate;
             spec.theta_deg = theta;
             spec.J = J;
             spec.beta75_deg = beta75;
             spec.keep_going = keep_going;
             spec.threads = threads;
             spec.theta_name = "theta", spec.J_name = "J", spec.beta75_name = "beta75";
             propopt::SweepResult s;
             {
               py::gil_scoped_release unlocked;
               s = propopt::run_sweep(a, spec);
             }
             return sweep_columns(s);
           },
           py::arg("laminate"), py::arg("theta"), py::arg("J"), py::arg("beta75"),
           py::arg("keep_going"), py::arg("threads"));

  m.def("ply_angles",
        [](const std::string& laminate, const std::vector<double>& values) {
          return propopt::parse_laminate(laminate).ply_angles(values);
        },
        py::arg("laminate"), py::arg("values"),
        "the full ply stack of a stacking sequence (\"[0/90/theta]s\") with values for its variables");
}

}  // namespace propopt_python
