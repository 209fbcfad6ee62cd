// The coupled analysis seen as a function of the free ply angles with the design constraints'
// responses (design_constraints.hpp): C_T, C_P, eta and, as the constraints ask, the largest ply
// failure indices of the converged state (ply_stress.hpp), the tip deflection and the first natural
// frequency of the blade plate (fem/modal.hpp: the same clamped plate, with its centrifugal
// prestress when aeroelastic.centrifugal_stiffening is on), then CONMIN's g of each constraint.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "propopt/case_formats/design_constraints.hpp"
#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/studies/optimize/optimize_objective.hpp"

namespace propopt {

struct DesignPoint {
  PropellerCoefficients coefficients;
  DesignResponses responses;
  std::vector<double> g;  // one per constraint, CONMIN's normalised form (<= 0 feasible)
};

// Throws AnalysisError when the analysis fails (as PlyEvaluator).
using DesignEvaluator = std::function<DesignPoint(std::span<const double> variables_deg)>;

// The responses the constraints need of one coupled analysis of the full ply stack (others left 0).
// `constraints` must be resolved (resolve_bounds). Thread-safe.
DesignPoint evaluate_design(const CoupledAnalysis& analysis, std::span<const double> ply_angles_deg,
                            const OperatingCondition& op, const std::vector<DesignConstraint>& constraints);

// theta values -> the laminate's stack -> evaluate_design. The analysis, laminate and constraints
// must outlive the evaluator. What is the same for every laminate (the centrifugal load of the
// ply-failure constraints) is built once, with the evaluator.
DesignEvaluator design_evaluator(const CoupledAnalysis& analysis, const LaminateSpec& laminate, OperatingCondition op,
                                 const std::vector<DesignConstraint>& constraints);

// One laminate at several operating points, each with its own resolved constraints: the plate is
// built once and every value is the bits design_evaluator gives at that point; nullopt where that
// point's analysis fails (or the plate cannot be built).
struct DesignOperatingPoint {
  OperatingCondition op;
  std::vector<DesignConstraint> constraints;
};
using DesignEvaluatorAtPoints =
    std::function<std::vector<std::optional<DesignPoint>>(std::span<const double> variables_deg)>;
DesignEvaluatorAtPoints design_evaluator(const CoupledAnalysis& analysis, const LaminateSpec& laminate,
                                         std::vector<DesignOperatingPoint> points);

}  // namespace propopt
