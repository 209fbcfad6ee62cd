#include "calibration.hpp"

#include "aeroelastic.hpp"
#include "errors.hpp"
#include "optimize_analysis.hpp"

namespace propopt {

nlohmann::json::json_pointer case_key_pointer(const std::string& key) {
  std::string p;
  std::size_t begin = 0;
  while (begin <= key.size()) {
    const std::size_t end = std::min(key.find('.', begin), key.size());
    p += "/" + key.substr(begin, end - begin);
    begin = end + 1;
  }
  return nlohmann::json::json_pointer(p);
}

std::vector<PropellerCoefficients> metal_at(const CoupledAnalysis& analysis, const std::vector<CalibrationTarget>& targets) {
  std::vector<PropellerCoefficients> out;
  for (const auto& t : targets) out.push_back(coefficients_of(analysis.run_metal(t.op)));
  return out;
}

std::vector<double> metal_residuals(const std::vector<PropellerCoefficients>& metal,
                                    const std::vector<CalibrationTarget>& targets) {
  std::vector<double> r;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    r.push_back(metal[k].CT / targets[k].CT - 1.0);
    r.push_back(metal[k].CP / targets[k].CP - 1.0);
  }
  return r;
}

CalibrationParameter calibration_parameter(const std::string& name) {
  if (name == "chord_scale") return {"propeller.chord_scale", 0.2, 3.0, 1.0};
  if (name == "cd_scale") return {"airfoil.cd_scale", 0.2, 5.0, 1.0};
  if (name == "rpm") return {"operating.rpm", 200.0, 5000.0, 1000.0};
  if (name == "datum_offset") return {"propeller.datum_offset_deg", -10.0, 10.0, 0.0};
  if (name == "thickness_scale") return {"structure.thickness_scale", 0.2, 5.0, 1.0};
  throw InputError("calibration parameter '" + name +
                   "' is not one of chord_scale, cd_scale, rpm, datum_offset, thickness_scale");
}

double json_value_or(const nlohmann::json& j, const std::string& key, double fallback) {
  const auto ptr = case_key_pointer(key);
  if (!j.contains(ptr)) return fallback;
  const auto& v = j.at(ptr);
  if (!v.is_number()) throw InputError(key + " must be a number to be calibrated");
  return v.get<double>();
}

void set_case_value(nlohmann::json& case_json, const std::string& key, const nlohmann::json& value) {
  case_json[case_key_pointer(key)] = value;
}

std::vector<CalibrationTarget> paper_metal_targets(const PaperTables& paper) {
  std::vector<CalibrationTarget> targets;
  for (const std::string table : {"2", "3"}) {
    const PaperRow& ct = paper.optimization(table, "max C_T");
    const PaperRow& cp = paper.optimization(table, "min C_P");
    if (!ct.initial || !cp.initial || !ct.beta075_deg)
      throw InputError("paper-tables.csv: table " + table + " lacks initial C_T, C_P or beta");
    char label[96];
    std::snprintf(label, sizeof label, "Table %s (J = %g, beta75 = %g deg)", table.c_str(), ct.J, *ct.beta075_deg);
    targets.push_back({label, {ct.J, *ct.beta075_deg}, *ct.initial, *cp.initial});
  }
  return targets;
}

CalibrationResult calibrate(const OptimizationCase& base, const std::vector<CalibrationParameter>& parameters,
                            const std::vector<CalibrationTarget>& targets) {
  if (parameters.empty()) throw InputError("calibration: no parameter to fit");
  std::vector<double> start, lower, upper;
  for (const auto& p : parameters) {
    start.push_back(json_value_or(base.json, p.key, p.fallback));
    lower.push_back(p.lower);
    upper.push_back(p.upper);
  }
  auto case_with = [&](std::span<const double> values) {
    nlohmann::json j = base.json;
    for (std::size_t i = 0; i < parameters.size(); ++i) set_case_value(j, parameters[i].key, values[i]);
    return j;
  };
  // Residuals: C_T/C_T,paper - 1 and C_P/C_P,paper - 1 of the metal blade at every target.
  const ResidualFunction residuals = [&](std::span<const double> values) {
    const Case c = build_case(case_with(values), base.dir, base.file);
    return metal_residuals(metal_at(CoupledAnalysis(c), targets), targets);
  };
  CalibrationResult result;
  result.fit = fit_least_squares(residuals, start, lower, upper);
  result.calibrated_json = case_with(result.fit.parameters);
  result.calibrated_case = build_case(result.calibrated_json, base.dir, base.file);
  for (std::size_t i = 0; i < parameters.size(); ++i)
    result.values.push_back({parameters[i].key, start[i], result.fit.parameters[i]});
  const auto before = metal_at(CoupledAnalysis(base.analysis_case), targets);
  const auto after = metal_at(CoupledAnalysis(result.calibrated_case), targets);
  for (std::size_t k = 0; k < targets.size(); ++k) result.checks.push_back({targets[k], before[k], after[k]});
  return result;
}

}  // namespace propopt
