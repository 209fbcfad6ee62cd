// Typed edits of the optimization settings by key path (optimize_settings_edit.hpp).
#include "propopt/case_formats/optimize_settings_edit.hpp"

#include <algorithm>
#include <functional>
#include <string_view>

#include <conmin/options.hpp>

#include "propopt/base/errors.hpp"

namespace propopt {
namespace {

constexpr std::string_view kBlock = "optimization";
constexpr std::string_view kConminPrefix = "optimization.conmin.";

// The CONMIN controls that are not the optimization's unknowns: IPRINT prints, NFDG = 0 is the
// only gradient the ply-angle problems have (finite differences), N1..N5 size the work arrays and
// CONSTANTS picks the legacy literals of the port's validation.
bool is_study_control(const std::string& name) {
  static const std::vector<std::string> excluded = {"IPRINT", "NFDG", "N1", "N2", "N3", "N4", "N5", "CONSTANTS"};
  return std::find(excluded.begin(), excluded.end(), name) == excluded.end();
}

bool is_editable(const std::string& key) {
  const auto& keys = editable_optimization_keys();
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

void require_editable(const std::string& key) {
  if (is_editable(key)) return;
  std::string list;
  for (const auto& k : editable_optimization_keys()) list += (list.empty() ? "" : ", ") + k;
  throw InputError("optimization setting '" + key + "' cannot be edited (editable: " + list + ")");
}

nlohmann::json json_value(const SettingValue& value) {
  return std::visit([](const auto& v) { return nlohmann::json(v); }, value);
}

// {"conmin": {"ITMAX": v}} for "optimization.conmin.ITMAX", {"start_deg": v} for "optimization.start_deg".
nlohmann::json block_of(const CaseSetting& setting) {
  if (setting.key.rfind(kConminPrefix, 0) == 0)
    return {{"conmin", {{setting.key.substr(kConminPrefix.size()), json_value(setting.value)}}}};
  return {{setting.key.substr(kBlock.size() + 1), json_value(setting.value)}};
}

}  // namespace

const std::vector<std::string>& editable_optimization_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& name : conmin::option_names())
      if (is_study_control(name)) k.push_back(std::string(kConminPrefix) + name);
    for (const char* name : {"start_deg", "angle_unit", "objective_scale"}) k.push_back(std::string(kBlock) + "." + name);
    return k;
  }();
  return keys;
}

void apply_optimization_setting(OptimizationSettings& s, const CaseSetting& setting) {
  require_editable(setting.key);
  // The case file's reader checks the value; N1..N5 are not editable, so the work-array budget
  // the reader checked for the case stays as it was (allow_large: not checked again).
  OptimizationSettings edited = s;
  read_optimization_settings_into(edited, block_of(setting), std::string(kBlock), true);
  s = std::move(edited);
}

SettingValue optimization_setting_of(const OptimizationSettings& s, const std::string& key) {
  require_editable(key);
  if (key.rfind(kConminPrefix, 0) == 0) return conmin::get_by_name(s.conmin, key.substr(kConminPrefix.size()));
  if (key == "optimization.angle_unit") return std::string(angle_unit_name(s.formulation.angle_unit));
  if (key == "optimization.objective_scale") return s.formulation.objective_scale;
  if (s.start_deg.empty()) return s.start_every_deg;
  if (std::adjacent_find(s.start_deg.begin(), s.start_deg.end(), std::not_equal_to<>()) == s.start_deg.end())
    return s.start_deg.front();
  throw InputError("optimization.start_deg is a list of different angles, not one setting");
}

}  // namespace propopt
