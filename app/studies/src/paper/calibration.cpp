#include "propopt/studies/paper/calibration.hpp"

#include <cmath>
#include <cstdio>

#include "propopt/base/errors.hpp"
#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/runtime/interrupt.hpp"
#include "propopt/studies/optimize/optimize_analysis.hpp"

namespace propopt {

std::vector<PropellerCoefficients> metal_at(const CoupledAnalysis& analysis, const std::vector<CalibrationTarget>& targets) {
  std::vector<PropellerCoefficients> out;
  for (const auto& t : targets) {
    throw_if_interrupted();  // every analysis of the fit: a signal stops the calibration here
    out.push_back(coefficients_of(analysis.run_metal(t.op)));
  }
  return out;
}

std::vector<double> metal_residuals(const std::vector<PropellerCoefficients>& metal,
                                    const std::vector<CalibrationTarget>& targets) {
  std::vector<double> r;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    r.push_back(metal[k].CT / targets[k].CT - 1.0);
    if (targets[k].fit_CP) r.push_back(metal[k].CP / targets[k].CP - 1.0);
  }
  return r;
}

CalibrationParameter calibration_parameter(const std::string& name) {
  if (name == "chord_scale") return {"propeller.chord_scale", 0.2, 3.0};
  if (name == "cd_scale") return {"airfoil.cd_scale", 0.2, 5.0};
  if (name == "rpm") return {"operating.rpm", 200.0, 5000.0};
  if (name == "datum_offset") return {"propeller.datum_offset_deg", -10.0, 10.0};
  if (name == "thickness_scale") return {"structure.thickness_scale", 0.2, 5.0};
  throw InputError("calibration parameter '" + name +
                   "' is not one of chord_scale, cd_scale, rpm, datum_offset, thickness_scale");
}

Case case_with(const Case& base, const std::vector<CalibrationParameter>& parameters, std::span<const double> values) {
  Case c = base;
  for (std::size_t i = 0; i < parameters.size(); ++i) apply_setting(c, {parameters[i].key, values[i]});
  return c;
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

std::vector<CalibrationTarget> paper_figure5_metal_targets(const PaperTables& paper) {
  const std::vector<CalibrationTarget> states = paper_metal_targets(paper);
  std::vector<CalibrationTarget> targets;
  for (const PaperRow* r : paper.figure5()) {
    if (r->objective != "metallic C_T") continue;
    if (!r->initial || !r->beta075_deg)
      throw InputError("paper-tables.csv: fig5 metallic C_T at J = " + std::to_string(r->J) + " lacks its value or beta");
    bool repeated = false;
    for (const auto& s : states) repeated |= std::abs(s.op.J - r->J) < 1e-9 && std::abs(s.op.beta75_deg - *r->beta075_deg) < 1e-9;
    if (repeated) continue;
    char label[96];
    std::snprintf(label, sizeof label, "Fig. 5 (J = %g, beta75 = %g deg)", r->J, *r->beta075_deg);
    targets.push_back({label, {r->J, *r->beta075_deg}, *r->initial, 0.0, false});
  }
  return targets;
}

CalibrationResult calibrate(const OptimizationCase& base, const std::vector<CalibrationParameter>& parameters,
                            const std::vector<CalibrationTarget>& targets) {
  if (parameters.empty()) throw InputError("calibration: no parameter to fit");
  std::vector<double> start, lower, upper;
  for (const auto& p : parameters) {
    start.push_back(number_setting(base.analysis_case, p.key));
    lower.push_back(p.lower);
    upper.push_back(p.upper);
  }
  // Residuals: C_T/C_T,paper - 1 and C_P/C_P,paper - 1 of the metal blade at every target. Each
  // trial edits the typed case: nothing is re-read.
  const ResidualFunction residuals = [&](std::span<const double> values) {
    const Case c = case_with(base.analysis_case, parameters, values);
    return metal_residuals(metal_at(CoupledAnalysis(c), targets), targets);
  };
  CalibrationResult result;
  result.fit = fit_least_squares(residuals, start, lower, upper);
  result.calibrated = base;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    apply_setting(result.calibrated, {parameters[i].key, result.fit.parameters[i]});
    result.values.push_back({parameters[i].key, start[i], result.fit.parameters[i]});
  }
  const auto before = metal_at(CoupledAnalysis(base.analysis_case), targets);
  const auto after = metal_at(CoupledAnalysis(result.calibrated.analysis_case), targets);
  for (std::size_t k = 0; k < targets.size(); ++k) result.checks.push_back({targets[k], before[k], after[k]});
  return result;
}

}  // namespace propopt
