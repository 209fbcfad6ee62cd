#include "propopt/studies/optimize/optimize_analysis.hpp"

namespace propopt {

PropellerCoefficients coefficients_of(const CoupledResult& r) { return {r.CT, r.CP, r.eta}; }

namespace {

std::optional<PropellerCoefficients> stored(const EvaluationMemo* memo, std::span<const double> stack,
                                            const OperatingCondition& op) {
  return memo ? memo->find(stack, op) : std::nullopt;
}

void store(EvaluationMemo* memo, std::span<const double> stack, const OperatingCondition& op,
           const PropellerCoefficients& c) {
  if (memo) memo->store(stack, op, c);
}

}  // namespace

PlyEvaluator ply_evaluator(const CoupledAnalysis& analysis, const LaminateSpec& laminate, OperatingCondition op,
                           EvaluationMemo* memo) {
  return [&analysis, &laminate, op, memo](std::span<const double> theta_deg) {
    const std::vector<double> stack = laminate.ply_angles(theta_deg);
    if (const auto c = stored(memo, stack, op)) return *c;
    const PropellerCoefficients c = coefficients_of(analysis.run(stack, op));
    store(memo, stack, op, c);
    return c;
  };
}

PlyEvaluatorAtPoints ply_evaluator(const CoupledAnalysis& analysis, const LaminateSpec& laminate,
                                   std::vector<OperatingCondition> ops, EvaluationMemo* memo) {
  return [&analysis, &laminate, ops = std::move(ops), memo](std::span<const double> theta_deg) {
    const std::vector<double> stack = laminate.ply_angles(theta_deg);
    std::vector<std::optional<PropellerCoefficients>> values(ops.size());
    bool all_stored = true;
    for (std::size_t p = 0; p < ops.size(); ++p) all_stored = (values[p] = stored(memo, stack, ops[p])) && all_stored;
    if (all_stored) return values;
    std::shared_ptr<const BladeStructure> blade;  // built only when a point is missing
    try {
      blade = analysis.structure(stack);
    } catch (const AnalysisError&) {
      return std::vector<std::optional<PropellerCoefficients>>(ops.size());
    }
    for (std::size_t p = 0; p < ops.size(); ++p) {
      if (values[p]) continue;
      try {
        values[p] = coefficients_of(analysis.run(*blade, ops[p]));
        store(memo, stack, ops[p], *values[p]);
      } catch (const AnalysisError&) {
      }
    }
    return values;
  };
}

}  // namespace propopt
