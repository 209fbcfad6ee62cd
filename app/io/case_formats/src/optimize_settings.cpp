#include "propopt/case_formats/optimize_settings.hpp"

#include <stdexcept>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_limits.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/case_formats/case_key_values.hpp"
#include "propopt/formats/json_block.hpp"

namespace propopt {
namespace {

// CONMIN's controls by legacy name (conmin::set_by_name checks the names and values).
void read_conmin_block(const JsonBlock& block, conmin::Options& options) {
  for (const auto& name : block.keys()) {
    try {
      if (block.is_text(name)) {
        if (name != "CONSTANTS" && name != "constants") throw std::invalid_argument("only CONSTANTS takes a text value");
        conmin::set_constants_by_name(options, block.text(name));
      } else {
        conmin::set_by_name(options, name, block.number(name));
      }
    } catch (const std::invalid_argument& e) {
      throw InputError(block.path(name) + ": " + e.what());
    }
  }
}

// N1..N5 of a case's optimization: the ply-angle problems have at most a few variables and
// constraints, so the arrays are bounded with NDV = 1, NCON = 0 (nothing a ply-angle problem needs
// comes near the budget; --allow-large runs it anyway, as for a problem file).
void check_conmin_dimensions(const conmin::Options& o, const std::string& where, bool allow_large) {
  const limits::ConminDimensions given{static_cast<double>(o.n1), static_cast<double>(o.n2), static_cast<double>(o.n3),
                                       static_cast<double>(o.n4), static_cast<double>(o.n5)};
  limits::check_work_bytes(limits::conmin_work_bytes(1, 0, given), where + ".N1..N5: CONMIN's work arrays", allow_large, 0,
                           "leave N1..N5 at 0, CONMIN's defaults, or --allow-large runs it anyway");
}

// "start_deg": a list (one angle per free angle, checked against the laminate by start_angles) or
// one number, the start of every free angle.
void read_start(const JsonBlock& block, OptimizationSettings& s) {
  if (block.at("start_deg").is_number()) {
    s.start_every_deg = key_number(block, "optimization.start_deg");
    s.start_deg.clear();
  } else {
    s.start_deg = block.number_list("start_deg");
  }
}

}  // namespace

std::string_view angle_unit_name(AngleUnit unit) { return unit == AngleUnit::degrees ? "deg" : "rad"; }

OptimizationSettings read_optimization_settings(const nlohmann::json& json, const std::string& where, bool allow_large) {
  OptimizationSettings s;
  read_optimization_settings_into(s, json, where, allow_large);
  return s;
}

void read_optimization_settings_into(OptimizationSettings& s, const nlohmann::json& json, const std::string& where,
                                     bool allow_large) {
  if (json.is_null()) return;
  const JsonBlock block(json, where);
  reject_keys_not_in_table(block, "optimization");
  if (block.has("conmin")) {
    read_conmin_block(block.block("conmin"), s.conmin);
    check_conmin_dimensions(s.conmin, block.path("conmin"), allow_large);
  }
  if (block.has("start_deg")) read_start(block, s);
  s.formulation.objective_scale = key_number(block, "optimization.objective_scale", s.formulation.objective_scale);
  s.formulation.angle_unit =
      block.choice("angle_unit", s.formulation.angle_unit, {{"deg", AngleUnit::degrees}, {"rad", AngleUnit::radians}});
  s.report_iprint = key_count(block, "optimization.report_iprint", s.report_iprint);
  s.fd_threads = key_count(block, "optimization.fd_threads", s.fd_threads);
  if (block.has("constraints")) s.constraints = read_design_constraints(json, where);
}

std::vector<double> start_angles(const OptimizationSettings& settings, std::size_t variables) {
  if (settings.start_deg.empty()) return std::vector<double>(variables, settings.start_every_deg);
  if (settings.start_deg.size() != variables)
    throw InputError("optimization.start_deg has " + std::to_string(settings.start_deg.size()) +
                     " angles, the laminate has " + std::to_string(variables) + " free angles");
  for (std::size_t i = 0; i < variables; ++i)
    check_key_value(case_key("optimization.start_deg"), settings.start_deg[i], "optimization.start_deg[" + std::to_string(i) + "]");
  return settings.start_deg;
}

nlohmann::json to_json(const OptimizationSettings& s) {
  nlohmann::json controls = nlohmann::json::object();
  for (const auto& name : conmin::option_names()) {
    const double v = conmin::get_by_name(s.conmin, name);
    if (v != 0.0) controls[name] = v;
  }
  // start_deg as the case file gives it: a list, or the one number of every angle when it is not the default.
  const bool every = s.start_deg.empty() && s.start_every_deg != kDefaultStartDeg;
  nlohmann::json j = {{"conmin_controls_set", controls},
                      {"start_deg", every ? nlohmann::json(s.start_every_deg) : nlohmann::json(s.start_deg)},
                      {"objective_scale", s.formulation.objective_scale},
                      {"angle_unit", std::string(angle_unit_name(s.formulation.angle_unit))},
                      {"report_iprint", s.report_iprint}};
  if (!s.constraints.empty()) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& c : s.constraints) list.push_back({{"type", to_string(c.kind)}, {"given_in", c.source}, {"constraint", c.name()}});
    j["constraints"] = list;
  }
  return j;
}

}  // namespace propopt
