// Constraint responses of one design (design_evaluation.hpp).
#include "design_evaluation.hpp"

#include <algorithm>
#include <numbers>

#include "blade_structure.hpp"
#include "errors.hpp"
#include "fem/modal.hpp"
#include "ply_stress.hpp"

namespace propopt {
namespace {

bool any_of_kind(const std::vector<DesignConstraint>& cs, ConstraintKind k) {
  return std::any_of(cs.begin(), cs.end(), [k](const DesignConstraint& c) { return c.kind == k; });
}

std::vector<SectionLoad> converged_loads(const CoupledResult& r) {
  std::vector<SectionLoad> loads(r.section_force_N.size());
  for (std::size_t e = 0; e < loads.size(); ++e) loads[e] = {r.section_force_N[e], r.section_moment_Nm[e]};
  return loads;
}

double first_frequency_hz(const BladeStructure& blade, double density) {
  const fem::PlateModel& p = blade.plate();
  fem::ModalSettings ms;
  ms.modes = 1;
  const auto modes = fem::natural_modes(p.mesh(), p.material(), p.layup(), fem::PlyDensities::uniform(density),
                                        p.boundary(), p.settings(), ms);
  return modes.front().frequency_hz;
}

}  // namespace

DesignPoint evaluate_design(const CoupledAnalysis& analysis, std::span<const double> plies, const OperatingCondition& op,
                            const std::vector<DesignConstraint>& constraints) {
  const Case& c = analysis.config();
  const auto blade = analysis.structure(plies);
  const CoupledResult r = analysis.run(*blade, op);
  DesignPoint d;
  d.coefficients = {r.CT, r.CP, r.eta};
  d.responses.CT = r.CT;
  d.responses.tip_deflection_m = r.tip_deflection_m;
  const double omega = 2.0 * std::numbers::pi * c.operating.rpm / 60.0;
  try {
    if (any_of_kind(constraints, ConstraintKind::tsai_wu) || any_of_kind(constraints, ConstraintKind::max_stress)) {
      const PlyFailure f = blade_ply_failure(*blade, converged_loads(r), c.material_density, omega);
      d.responses.tsai_wu = f.tsai_wu;
      d.responses.max_stress = f.max_stress;
    }
    if (any_of_kind(constraints, ConstraintKind::frequency)) d.responses.first_frequency_hz = first_frequency_hz(*blade, c.material_density);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("design constraints: ") + e.what());
  } catch (const std::runtime_error& e) {
    throw AnalysisError("design constraints of laminate " + format_stack(plies) + ": " + e.what());
  }
  for (const auto& k : constraints) d.g.push_back(normalized_g(k, d.responses));
  return d;
}

DesignEvaluator design_evaluator(const CoupledAnalysis& analysis, const LaminateSpec& laminate, OperatingCondition op,
                                 const std::vector<DesignConstraint>& constraints) {
  return [&analysis, &laminate, op, &constraints](std::span<const double> theta_deg) {
    const std::vector<double> stack = laminate.ply_angles(theta_deg);
    return evaluate_design(analysis, stack, op, constraints);
  };
}

}  // namespace propopt
