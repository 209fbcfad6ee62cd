#include "optimize_settings.hpp"

#include <cmath>
#include <stdexcept>

#include "errors.hpp"

namespace propopt {
namespace {

double number_at(const nlohmann::json& j, const std::string& where) {
  if (!j.is_number()) throw InputError(where + " must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(where + " must be finite");
  return v;
}

int integer_at(const nlohmann::json& j, const std::string& where, int lo, int hi) {
  const double v = number_at(j, where);
  if (v != std::floor(v) || v < lo || v > hi)
    throw InputError(where + " must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<int>(v);
}

void read_conmin_block(const nlohmann::json& block, const std::string& where, conmin::Options& options) {
  if (!block.is_object()) throw InputError(where + " must be an object of CONMIN controls by legacy name");
  for (const auto& [name, value] : block.items()) {
    const std::string key = where + "." + name;
    try {
      if (value.is_string()) {
        if (name != "CONSTANTS" && name != "constants") throw std::invalid_argument("only CONSTANTS takes a text value");
        conmin::set_constants_by_name(options, value.get<std::string>());
      } else {
        conmin::set_by_name(options, name, number_at(value, key));
      }
    } catch (const std::invalid_argument& e) {
      throw InputError(key + ": " + e.what());
    }
  }
}

}  // namespace

AngleUnit parse_angle_unit(std::string_view name) {
  if (name == "deg") return AngleUnit::degrees;
  if (name == "rad") return AngleUnit::radians;
  throw InputError("angle unit '" + std::string(name) + "' is not one of deg, rad");
}

std::string_view angle_unit_name(AngleUnit unit) { return unit == AngleUnit::degrees ? "deg" : "rad"; }

OptimizationSettings read_optimization_settings(const nlohmann::json& block, const std::string& where) {
  OptimizationSettings s;
  if (block.is_null()) return s;
  if (!block.is_object()) throw InputError(where + " must be an object");
  for (const auto& [name, value] : block.items()) {
    const std::string key = where + "." + name;
    if (name == "conmin") {
      read_conmin_block(value, key, s.conmin);
    } else if (name == "start_deg") {
      if (!value.is_array()) throw InputError(key + " must be a list of angles in degrees");
      s.start_deg.clear();
      for (std::size_t i = 0; i < value.size(); ++i)
        s.start_deg.push_back(number_at(value[i], key + "[" + std::to_string(i) + "]"));
    } else if (name == "objective_scale") {
      s.formulation.objective_scale = number_at(value, key);
      if (!(s.formulation.objective_scale > 0.0)) throw InputError(key + " must be > 0");
    } else if (name == "angle_unit") {
      if (!value.is_string()) throw InputError(key + " must be \"deg\" or \"rad\"");
      try {
        s.formulation.angle_unit = parse_angle_unit(value.get<std::string>());
      } catch (const InputError& e) {
        throw InputError(key + ": " + e.what());
      }
    } else if (name == "report_iprint") {
      s.report_iprint = integer_at(value, key, 0, 5);
    } else if (name == "fd_threads") {
      s.fd_threads = integer_at(value, key, 0, 256);
    } else if (name == "constraints") {
      s.constraints = read_design_constraints(block, where);
    } else {
      throw InputError(key + " is not a known key (conmin, start_deg, objective_scale, angle_unit, report_iprint, fd_threads, constraints)");
    }
  }
  return s;
}

std::vector<double> start_angles(const OptimizationSettings& settings, std::size_t variables) {
  if (settings.start_deg.empty()) return std::vector<double>(variables, kDefaultStartDeg);
  if (settings.start_deg.size() != variables)
    throw InputError("optimization.start_deg has " + std::to_string(settings.start_deg.size()) +
                     " angles, the laminate has " + std::to_string(variables) + " free angles");
  for (std::size_t i = 0; i < variables; ++i)
    if (settings.start_deg[i] < -90.0 || settings.start_deg[i] > 90.0)
      throw InputError("optimization.start_deg[" + std::to_string(i) + "] must be in -90..90 (got " +
                       std::to_string(settings.start_deg[i]) + ")");
  return settings.start_deg;
}

nlohmann::json to_json(const OptimizationSettings& s) {
  nlohmann::json controls = nlohmann::json::object();
  for (const auto& name : conmin::option_names()) {
    const double v = conmin::get_by_name(s.conmin, name);
    if (v != 0.0) controls[name] = v;
  }
  nlohmann::json j = {{"conmin_controls_set", controls},
                      {"start_deg", s.start_deg},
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
