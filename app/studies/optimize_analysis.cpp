#include "optimize_analysis.hpp"

namespace propopt {

PropellerCoefficients coefficients_of(const CoupledResult& r) { return {r.CT, r.CP, r.eta}; }

PlyEvaluator ply_evaluator(const CoupledAnalysis& analysis, const LaminateSpec& laminate, OperatingCondition op) {
  return [&analysis, &laminate, op](std::span<const double> theta_deg) {
    const std::vector<double> stack = laminate.ply_angles(theta_deg);
    return coefficients_of(analysis.run(stack, op));
  };
}

PlyEvaluatorAtPoints ply_evaluator(const CoupledAnalysis& analysis, const LaminateSpec& laminate,
                                   std::vector<OperatingCondition> ops) {
  return [&analysis, &laminate, ops = std::move(ops)](std::span<const double> theta_deg) {
    std::vector<std::optional<PropellerCoefficients>> values(ops.size());
    std::shared_ptr<const BladeStructure> blade;
    try {
      blade = analysis.structure(laminate.ply_angles(theta_deg));
    } catch (const AnalysisError&) {
      return values;
    }
    for (std::size_t p = 0; p < ops.size(); ++p) {
      try {
        values[p] = coefficients_of(analysis.run(*blade, ops[p]));
      } catch (const AnalysisError&) {
      }
    }
    return values;
  };
}

}  // namespace propopt
