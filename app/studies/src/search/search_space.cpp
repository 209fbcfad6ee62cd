#include "propopt/studies/search/search_space.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "propopt/base/errors.hpp"
#include "propopt/case_formats/optimize_settings_edit.hpp"

namespace propopt {
namespace {

// ordered: the settings keep the order written (combinations are numbered row-major in it).
using json = nlohmann::ordered_json;

[[noreturn]] void bad(const std::string& field, const std::string& why) {
  throw InputError("SPACE.json: " + field + ": " + why);
}

SettingValue level_of(const json& j, const std::string& field) {
  if (j.is_boolean()) return j.get<bool>();
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) return j.get<std::string>();
  bad(field, "a level must be a number, true/false or a name (got " + j.dump() + ")");
}

// A fit setting by the calibration's name ("chord_scale") or its case key ("propeller.chord_scale").
CalibrationParameter fit_parameter(const std::string& name, const std::string& field) {
  for (const char* known : {"chord_scale", "cd_scale", "rpm", "datum_offset", "thickness_scale"}) {
    const CalibrationParameter p = calibration_parameter(known);
    if (name == known || name == p.key) return p;
  }
  bad(field, "'" + name +
                 "' is not a calibration parameter (chord_scale, cd_scale, rpm, datum_offset, thickness_scale, or "
                 "their case keys propeller.chord_scale, airfoil.cd_scale, operating.rpm, "
                 "propeller.datum_offset_deg, structure.thickness_scale)");
}

SearchTarget target_of(const json& j, const std::string& field) {
  const std::string t = j.is_string() ? j.get<std::string>() : j.dump();
  if (t == "metal") return SearchTarget::metal;
  if (t == "figure5_metal") return SearchTarget::figure5_metal;
  if (t == "figure5_band") return SearchTarget::figure5_band;
  bad(field, "'" + t + "' is not one of metal, figure5_metal, figure5_band");
}

void parse_axes(const json& settings, const OptimizationCase& base, SearchSpace& space) {
  if (!settings.is_object() || settings.empty()) bad("settings", "an object of at least one setting and its levels");
  std::size_t product = 1;
  for (const auto& [key, levels] : settings.items()) {
    const std::string field = "settings." + key;
    if (!levels.is_array() || levels.empty()) bad(field, "a non-empty list of levels (an empty product)");
    SearchAxis axis{key, {}};
    for (std::size_t i = 0; i < levels.size(); ++i) {
      const std::string lf = field + "[" + std::to_string(i) + "]";
      axis.levels.push_back(level_of(levels[i], lf));
      OptimizationCase probe = base;
      try {
        apply_search_setting(probe, {key, axis.levels.back()});
      } catch (const InputError& e) {
        bad(lf, e.what());
      }
    }
    if (product > kMaxCombinations / axis.levels.size())
      bad("settings", "more than " + std::to_string(kMaxCombinations) + " combinations");
    product *= axis.levels.size();
    space.axes.push_back(std::move(axis));
  }
}

void parse_fit(const json& fit, SearchSpace& space) {
  if (!fit.is_array()) bad("fit", "a list of stages {\"settings\": [...], \"targets\": ...}");
  for (std::size_t i = 0; i < fit.size(); ++i) {
    const std::string field = "fit[" + std::to_string(i) + "]";
    const json& stage = fit[i];
    if (!stage.is_object()) bad(field, "an object {\"settings\": [...], \"targets\": ...}");
    for (const auto& [k, v] : stage.items())
      if (k != "settings" && k != "targets") bad(field + "." + k, "unknown key (settings, targets)");
    if (!stage.contains("settings") || !stage["settings"].is_array() || stage["settings"].empty())
      bad(field + ".settings", "a non-empty list of calibration parameters");
    if (!stage.contains("targets")) bad(field + ".targets", "missing (metal, figure5_metal, figure5_band)");
    FitStage s;
    s.target = target_of(stage["targets"], field + ".targets");
    for (std::size_t j = 0; j < stage["settings"].size(); ++j) {
      const std::string sf = field + ".settings[" + std::to_string(j) + "]";
      const json& name = stage["settings"][j];
      if (!name.is_string()) bad(sf, "a calibration parameter's name");
      const CalibrationParameter p = fit_parameter(name.get<std::string>(), sf);
      for (const auto& axis : space.axes)
        if (axis.key == p.key) bad(sf, "'" + p.key + "' is fitted and also searched (settings." + axis.key + ")");
      s.parameters.push_back(p);
    }
    if (s.target == SearchTarget::figure5_band && s.parameters.size() != 1)
      bad(field + ".settings", "figure5_band fits exactly one setting (the blade's flexibility)");
    space.fit.push_back(std::move(s));
  }
}

void parse_tables(const json& tables, SearchSpace& space) {
  if (!tables.is_array() || tables.empty()) bad("tables", "a non-empty list of 1, 2, 3");
  space.tables.clear();
  for (const std::string t : {"1", "2", "3"})
    for (const auto& j : tables) {
      const std::string name = j.is_number_integer() ? std::to_string(j.get<int>()) : (j.is_string() ? j.get<std::string>() : j.dump());
      if (name != "1" && name != "2" && name != "3") bad("tables", "'" + name + "' is not one of 1, 2, 3");
      if (name == t) {
        space.tables.push_back(t);
        break;
      }
    }
}

}  // namespace

const char* to_string(SearchTarget t) {
  switch (t) {
    case SearchTarget::metal: return "metal";
    case SearchTarget::figure5_metal: return "figure5_metal";
    case SearchTarget::figure5_band: return "figure5_band";
  }
  return "?";
}

std::size_t SearchSpace::size() const {
  std::size_t n = 1;
  for (const auto& a : axes) n *= a.levels.size();
  return n;
}

std::vector<CaseSetting> SearchSpace::combination(std::size_t k) const {
  std::vector<CaseSetting> out(axes.size());
  for (std::size_t i = axes.size(); i-- > 0;) {
    const std::size_t n = axes[i].levels.size();
    out[i] = {axes[i].key, axes[i].levels[k % n]};
    k /= n;
  }
  return out;
}

void apply_search_setting(OptimizationCase& c, const CaseSetting& setting) {
  if (setting.key.rfind("optimization.", 0) == 0)
    apply_optimization_setting(c.settings, setting);
  else
    apply_setting(c, setting);
}

std::optional<std::size_t> case_combination(const SearchSpace& space, const OptimizationCase& base) {
  std::size_t k = 0;
  for (const auto& axis : space.axes) {
    SettingValue own;
    try {
      own = axis.key.rfind("optimization.", 0) == 0 ? optimization_setting_of(base.settings, axis.key)
                                                    : setting_of(base.analysis_case, axis.key);
    } catch (const InputError&) {
      return std::nullopt;  // a case value no single level names (start angles that differ)
    }
    const auto at = std::find(axis.levels.begin(), axis.levels.end(), own);
    if (at == axis.levels.end()) return std::nullopt;
    k = k * axis.levels.size() + static_cast<std::size_t>(at - axis.levels.begin());
  }
  return k;
}

std::string combination_text(const std::vector<CaseSetting>& settings) {
  std::string s;
  for (const auto& h : settings) s += (s.empty() ? "" : "; ") + h.key + "=" + setting_text(h.value);
  return s.empty() ? "the case as given" : s;
}

SearchSpace parse_search_space(const std::string& json_text, const OptimizationCase& base) {
  json j;
  try {
    j = json::parse(json_text);
  } catch (const json::parse_error& e) {
    throw InputError(std::string("SPACE.json: not valid JSON: ") + e.what());
  }
  if (!j.is_object()) bad("(top level)", "an object with settings, fit, tables");
  for (const auto& [k, v] : j.items())
    if (k != "settings" && k != "fit" && k != "tables" && k != "comment")
      bad(k, "unknown key (settings, fit, tables, comment)");
  if (!j.contains("settings")) bad("settings", "missing");
  SearchSpace space;
  parse_axes(j["settings"], base, space);
  if (j.contains("fit")) parse_fit(j["fit"], space);
  if (j.contains("tables")) parse_tables(j["tables"], space);
  return space;
}

}  // namespace propopt
