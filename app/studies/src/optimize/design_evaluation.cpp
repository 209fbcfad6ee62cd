// Constraint responses of one design (design_evaluation.hpp).
#include "propopt/studies/optimize/design_evaluation.hpp"

#include <algorithm>
#include <memory>
#include <numbers>

#include "fem/modal.hpp"
#include "propopt/base/errors.hpp"
#include "propopt/coupling/blade_structure.hpp"
#include "propopt/coupling/ply_stress.hpp"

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

// The loads that are the same for every laminate of one analysis: the centrifugal nodal load of the
// ply-failure constraints (the blade geometry, density and rpm are the analysis's).
struct SharedLoads {
  std::optional<Eigen::VectorXd> centrifugal;
};

bool needs_ply_failure(const std::vector<DesignConstraint>& constraints) {
  return any_of_kind(constraints, ConstraintKind::tsai_wu) || any_of_kind(constraints, ConstraintKind::max_stress);
}

double omega_of(const Case& c) { return 2.0 * std::numbers::pi * c.operating.rpm / 60.0; }

SharedLoads shared_loads(const CoupledAnalysis& analysis, bool ply_failure) {
  SharedLoads l;
  const Case& c = analysis.config();
  if (ply_failure)
    l.centrifugal = centrifugal_nodal_loads(analysis.metal_structure()->geometry(), c.material_density, omega_of(c));
  return l;
}

DesignPoint evaluate_on(const CoupledAnalysis& analysis, const BladeStructure& blade, const OperatingCondition& op,
                        const std::vector<DesignConstraint>& constraints, const SharedLoads& loads) {
  const Case& c = analysis.config();
  const CoupledResult r = analysis.run(blade, op);
  DesignPoint d;
  d.coefficients = {r.CT, r.CP, r.eta};
  d.responses.CT = r.CT;
  d.responses.tip_deflection_m = r.tip_deflection_m;
  try {
    if (needs_ply_failure(constraints)) {
      const PlyFailure f = loads.centrifugal ? blade_ply_failure(blade, converged_loads(r), *loads.centrifugal)
                                             : blade_ply_failure(blade, converged_loads(r), c.material_density, omega_of(c));
      d.responses.tsai_wu = f.tsai_wu;
      d.responses.max_stress = f.max_stress;
    }
    if (any_of_kind(constraints, ConstraintKind::frequency)) d.responses.first_frequency_hz = first_frequency_hz(blade, c.material_density);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("design constraints: ") + e.what());
  } catch (const std::runtime_error& e) {
    throw AnalysisError("design constraints of laminate " + format_stack(blade.ply_angles_deg()) + ": " + e.what());
  }
  for (const auto& k : constraints) d.g.push_back(normalized_g(k, d.responses));
  return d;
}

}  // namespace

DesignPoint evaluate_design(const CoupledAnalysis& analysis, std::span<const double> plies, const OperatingCondition& op,
                            const std::vector<DesignConstraint>& constraints) {
  return evaluate_on(analysis, *analysis.structure(plies), op, constraints, SharedLoads{});
}

DesignEvaluator design_evaluator(const CoupledAnalysis& analysis, const LaminateSpec& laminate, OperatingCondition op,
                                 const std::vector<DesignConstraint>& constraints) {
  auto loads = std::make_shared<const SharedLoads>(shared_loads(analysis, needs_ply_failure(constraints)));
  return [&analysis, &laminate, op, &constraints, loads](std::span<const double> theta_deg) {
    return evaluate_on(analysis, *analysis.structure(laminate.ply_angles(theta_deg)), op, constraints, *loads);
  };
}

DesignEvaluatorAtPoints design_evaluator(const CoupledAnalysis& analysis, const LaminateSpec& laminate,
                                         std::vector<DesignOperatingPoint> points) {
  bool ply_failure = false;
  for (const auto& p : points) ply_failure = ply_failure || needs_ply_failure(p.constraints);
  auto loads = std::make_shared<const SharedLoads>(shared_loads(analysis, ply_failure));
  return [&analysis, &laminate, points = std::move(points), loads](std::span<const double> theta_deg) {
    std::vector<std::optional<DesignPoint>> values(points.size());
    std::shared_ptr<const BladeStructure> blade;
    try {
      blade = analysis.structure(laminate.ply_angles(theta_deg));
    } catch (const AnalysisError&) {
      return values;
    }
    for (std::size_t p = 0; p < points.size(); ++p) {
      try {
        values[p] = evaluate_on(analysis, *blade, points[p].op, points[p].constraints, *loads);
      } catch (const AnalysisError&) {
      }
    }
    return values;
  };
}

}  // namespace propopt
