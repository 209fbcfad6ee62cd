// The settings of a ply-angle optimization that the paper leaves open: CONMIN's controls (by legacy
// name; CONMIN's own defaults otherwise), the starting angles, the objective formulation and the
// printed-report level. Read from the case file's optional "optimization" block.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <conmin/options.hpp>

#include "design_constraints.hpp"
#include "optimize_objective.hpp"

namespace propopt {

struct OptimizationSettings {
  conmin::Options conmin;            // all zero: CONMIN's legacy defaults (ITMAX 20, DELFUN 1e-4, FDCH 0.01, ...)
  std::vector<double> start_deg;     // empty: every angle starts at kDefaultStartDeg
  ObjectiveFormulation formulation;  // F = -C_T (C_P, -eta), angles in degrees
  int report_iprint = 3;             // IPRINT of the legacy-format report file (printing only)
  std::vector<DesignConstraint> constraints;  // "constraints" (design_constraints.hpp); empty: side constraints only
  int fd_threads = 0;                // threads of CONMIN's parallel finite-difference gradient (0 = one per variable, capped by the hardware)
};

// The default start of every free ply angle: 0 deg, the middle of the side constraints
// -90..90 and the laminate without bending-twisting coupling (D16 = D26 = 0), so the optimizer is
// not biased towards either sign of the coupling it is meant to find.
inline constexpr double kDefaultStartDeg = 0.0;

// {"conmin": {"ITMAX": 40, "DELFUN": 1e-5, ...}, "start_deg": [0, 0], "objective_scale": 1,
//  "angle_unit": "deg" | "rad", "report_iprint": 3, "fd_threads": 0, "constraints": [...]}; every key optional, unknown
// keys and legacy names rejected (InputError naming the key path).
OptimizationSettings read_optimization_settings(const nlohmann::json& block,
                                                const std::string& where = "optimization");

// The start angles for `variables` free angles (the settings' start_deg, or kDefaultStartDeg);
// throws InputError if start_deg has the wrong count or leaves -90..90.
std::vector<double> start_angles(const OptimizationSettings& settings, std::size_t variables);

// The settings as JSON (for result.json), legacy names for the CONMIN controls that were set.
nlohmann::json to_json(const OptimizationSettings& settings);

}  // namespace propopt
