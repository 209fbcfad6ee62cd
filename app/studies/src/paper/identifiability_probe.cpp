#include "propopt/studies/paper/identifiability_probe.hpp"

#include <algorithm>
#include <cmath>

#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/studies/optimize/optimize_analysis.hpp"

namespace propopt {
namespace {

struct Measured {
  std::vector<double> residuals, effects;
};

Measured measure(const CoupledAnalysis& analysis, const std::vector<CalibrationTarget>& targets,
                 const std::vector<ProbedEffect>& effects, EvaluationMemo* memo) {
  const Case& c = analysis.config();
  Measured m;
  m.residuals = metal_residuals(metal_at(analysis, targets), targets);
  for (const auto& e : effects) {
    const PropellerCoefficients metal = coefficients_of(analysis.run_metal(e.spec.op));
    const LaminateSpec laminate = c.stack(e.spec.laminate);
    const PropellerCoefficients ours = ply_evaluator(analysis, laminate, e.spec.op, memo)(e.optimum_deg);
    m.effects.push_back(improvement_percent(e.spec.objective, objective_quantity(e.spec.objective, metal),
                                            objective_quantity(e.spec.objective, ours)));
  }
  return m;
}

}  // namespace

double probe_step(const CalibrationParameter& parameter, double value) {
  if (parameter.key == "propeller.datum_offset_deg") return 0.5;  // additive, degrees
  return 0.05 * std::max(std::abs(value), 1e-3);                  // 5 % of a scale or speed
}

IdentifiabilityInput probe_identifiability(const OptimizationCase& fitted, const CoupledAnalysis& analysis,
                                           const std::vector<CalibrationParameter>& parameters,
                                           const std::vector<CalibrationTarget>& targets,
                                           const std::vector<ProbedEffect>& effects, EvaluationMemo* memo) {
  IdentifiabilityInput in;
  const Measured base = measure(analysis, targets, effects, memo);
  in.residual_jacobian.assign(base.residuals.size(), std::vector<double>(parameters.size()));
  in.effect_jacobian.assign(base.effects.size(), std::vector<double>(parameters.size()));
  for (const auto& e : effects) in.effects.push_back(e.label);
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    in.parameters.push_back(parameters[k].key);
    const double value = number_setting(fitted.analysis_case, parameters[k].key);
    const CoupledAnalysis moved_analysis(
        with_setting(fitted, {parameters[k].key, value + probe_step(parameters[k], value)}).analysis_case);
    const Measured moved = measure(moved_analysis, targets, effects, nullptr);
    for (std::size_t i = 0; i < base.residuals.size(); ++i) in.residual_jacobian[i][k] = moved.residuals[i] - base.residuals[i];
    for (std::size_t i = 0; i < base.effects.size(); ++i) in.effect_jacobian[i][k] = moved.effects[i] - base.effects[i];
  }
  return in;
}

}  // namespace propopt
