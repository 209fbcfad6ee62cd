#include "propopt/studies/optimize/optimize_case.hpp"

#include "propopt/base/errors.hpp"
#include "propopt/case_formats/bem_case.hpp"
#include "propopt/case_formats/case_file.hpp"

namespace propopt {

OptimizationCase load_optimization_case(const std::optional<std::filesystem::path>& file, bool allow_large) {
  OptimizationCase oc;
  oc.file = file.value_or(default_case_path());
  oc.dir = oc.file.parent_path();
  oc.json = read_json_file(oc.file);
  if (!oc.json.is_object()) throw InputError(oc.file.string() + ": the case file must be a JSON object");
  if (oc.json.contains("optimization")) {
    try {
      oc.settings = read_optimization_settings(oc.json.at("optimization"), "optimization", allow_large);
    } catch (const InputError& e) {
      throw InputError(oc.file.string() + ": " + e.what());
    } catch (const nlohmann::json::exception& e) {  // a value of the wrong type that no reader checked
      throw InputError(oc.file.string() + ": " + e.what());
    }
  }
  oc.analysis_case = load_case(oc.file, oc.json, allow_large);
  return oc;
}

void apply_setting(OptimizationCase& oc, const CaseSetting& setting) {
  try {
    apply_setting(oc.analysis_case, setting);
  } catch (const InputError& e) {
    throw InputError(oc.file.string() + ": " + e.what());
  }
  record_setting(oc.json, setting);
}

OptimizationCase with_setting(const OptimizationCase& oc, const CaseSetting& setting) {
  OptimizationCase out = oc;
  apply_setting(out, setting);
  return out;
}

void apply_overrides(OptimizationCase& oc, const std::vector<CaseSetting>& overrides) {
  try {
    for (const auto& o : overrides) apply_setting(oc, o);
  } catch (const InputError& e) {
    throw InputError(std::string("command-line override: ") + e.what());
  }
}

OptimizationCase load_optimization_case(const CaseSource& source) {
  OptimizationCase oc = load_optimization_case(source.file, source.allow_large);
  apply_overrides(oc, source.overrides);
  return oc;
}

nlohmann::json written_case_json(const OptimizationCase& oc) { return with_absolute_paths(oc.json, oc.dir); }

}  // namespace propopt
