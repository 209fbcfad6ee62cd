#include "conmin_lab/outputs.hpp"

#include "propopt/common/output_text.hpp"
#include "propopt/formats/json_numbers.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace propopt {

using nlohmann::json;

std::string fortran_es25_17(double value) {
  if (!std::isfinite(value)) {
    const char* text = std::isnan(value) ? "NaN" : (value > 0 ? "Infinity" : "-Infinity");
    std::string s(text);
    return std::string(25 - s.size(), ' ') + s;
  }
  // printf gives "1.00000000000000000E+00"; Fortran's ES25.17 writes the exponent with three
  // digits when it fits (E+000), which is how the reference files look.
  char mantissa[40];
  std::snprintf(mantissa, sizeof mantissa, "%.17E", value);
  std::string s(mantissa);
  const auto e = s.find('E');
  const int exponent = std::atoi(s.c_str() + e + 1);
  char tail[16];
  std::snprintf(tail, sizeof tail, "E%c%03d", exponent < 0 ? '-' : '+', std::abs(exponent));
  s = s.substr(0, e) + tail;
  return s.size() < 25 ? std::string(25 - s.size(), ' ') + s : s;
}

std::string trace_csv(const conmin::Summary& summary, std::size_t ndv, std::size_t ncon) {
  propopt_common::OutputText out;
  out << "call,kind";
  for (std::size_t i = 1; i <= ndv; ++i) out << ",x" << i;
  out << ",obj";
  for (std::size_t j = 1; j <= ncon; ++j) out << ",g" << j;
  out << ",infog,iter\n";
  std::size_t call = 0;
  for (const auto& c : summary.calls) {
    out << ++call << ',' << (c.gradient ? "grad" : "obj");
    for (const double v : c.x) out << ',' << fortran_es25_17(v);
    out << ',' << fortran_es25_17(c.obj);
    for (const double v : c.g) out << ',' << fortran_es25_17(v);
    out << ',' << (c.finite_difference ? 1 : 0) << ',' << c.iter << '\n';
  }
  return out.str();
}

namespace {

json effective_options_json(const conmin::Options& o) {
  json j;
  for (const auto& name : conmin::option_names()) {
    const double v = conmin::get_by_name(o, name);
    if (name == "CONSTANTS")
      j[name] = v == 0 ? "legacy" : "double";
    else
      j[name] = v;
  }
  return j;
}

json parameters_json(const ConminProblem& p) {
  json j;
  j["NDV"] = p.ndv();
  j["NCON"] = p.ncon();
  j["NSIDE"] = p.has_side_constraints ? 1 : 0;
  for (const auto& [name, value] : p.options) j[name] = value;
  j["x0"] = p.initial;
  j["vlb"] = p.has_side_constraints ? json(p.lower) : json(nullptr);
  j["vub"] = p.has_side_constraints ? json(p.upper) : json(nullptr);
  j["isc"] = p.isc;
  if (p.option("NSCAL") < 0) j["scal"] = p.scale;
  return j;
}

json history_json(const conmin::Summary& s) {
  json a = json::array();
  for (const auto& h : s.history)
    a.push_back({{"iter", h.iter}, {"x", numbers(h.x)}, {"obj", number_or_null(h.obj)}, {"g", numbers(h.g)},
                 {"alpha", number_or_null(h.alpha)}, {"nac", h.active}, {"nvc", h.violated},
                 {"n_obj_calls", h.objective_calls}});
  return a;
}

}  // namespace

std::string result_json(const ConminProblem& problem, const conmin::Summary& s, const ConminRunDescription& run,
                        const json& extra) {
  json j;
  j["problem"] = problem.name;
  j["problem_file"] = run.problem_file;
  j["constants"] = run.constants;
  j["iprint_of_printed_output"] = run.iprint;
  j["parameters"] = parameters_json(problem);
  j["effective_options"] = effective_options_json(s.effective_options);
  json subs = json::array();
  for (const auto& sub : s.substitutions)
    subs.push_back({{"name", sub.name}, {"given", sub.given}, {"used", sub.used}, {"rule", sub.rule}});
  j["substitutions"] = subs;
  j["final"] = {{"x", numbers(s.x)}, {"obj", number_or_null(s.obj)}, {"g", numbers(s.g)}};
  j["iterations"] = s.iterations;
  j["n_obj_calls"] = s.calls.empty() ? s.objective_calls : static_cast<int>(std::count_if(
      s.calls.begin(), s.calls.end(), [](const auto& c) { return !c.gradient; }));
  j["n_obj_calls_for_finite_difference"] = s.finite_difference_calls;
  j["n_grad_calls"] = s.gradient_requests;
  j["conmin_counters"] = {{"NCAL1_function_evaluations", s.objective_calls},
                          {"NCAL2_gradient_evaluations", s.gradient_calls}};
  j["termination_reason"] = s.reason_text;
  j["termination"] = s.termination_messages;
  j["active_constraints"] = one_based(s.active);
  j["violated_constraints"] = one_based(s.violated);
  json side = json::array();  // -i: lower bound of x_i active, +i: upper bound
  for (const int b : s.active_side) side.push_back(b);
  j["active_side_constraints"] = side;
  j["history"] = history_json(s);
  if (extra.is_object())
    for (const auto& [key, value] : extra.items()) j[key] = value;
  return j.dump(1) + "\n";
}

}  // namespace propopt
