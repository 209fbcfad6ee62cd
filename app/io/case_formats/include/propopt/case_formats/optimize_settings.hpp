// The settings of a ply-angle optimization that the paper leaves open, in ONE struct: CONMIN's
// controls (by legacy name; CONMIN's own defaults otherwise), the starting angles, the objective
// formulation and the printed-report level. optimize_settings.cpp reads them from the case file's
// optional "optimization" block (the only reader of that block); app/studies runs them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <conmin/options.hpp>

#include "propopt/case_formats/design_constraints.hpp"

namespace propopt {

// How the maximization is posed to CONMIN, which minimizes. The paper writes "maximize C_T(theta)
// or minimize -C_T(theta)" with the angles in degrees and bounds -90..90, so the default is
// F = -C_T (C_P, -eta) in degrees. CONMIN's own tests are relative (DELFUN, DABFUN = 0.001 |F0|,
// ABOBJ1, ALPHAX), so a positive objective_scale leaves its path unchanged up to round-off; the angle
// unit does matter (FDCHM = 0.01 is an absolute finite-difference step in the variable's unit).
enum class AngleUnit { degrees, radians };
struct ObjectiveFormulation {
  double objective_scale = 1.0;           // F = sign * objective_scale * quantity
  AngleUnit angle_unit = AngleUnit::degrees;
};

std::string_view angle_unit_name(AngleUnit unit);

// The default start of every free ply angle: 0 deg, the middle of the side constraints
// -90..90 and the laminate without bending-twisting coupling (D16 = D26 = 0), so the optimizer is
// not biased towards either sign of the coupling it is meant to find.
inline constexpr double kDefaultStartDeg = 0.0;

struct OptimizationSettings {
  conmin::Options conmin;            // all zero: CONMIN's legacy defaults (ITMAX 20, DELFUN 1e-4, FDCH 0.01, ...)
  std::vector<double> start_deg;     // one per free angle; empty: every angle starts at start_every_deg
  double start_every_deg = kDefaultStartDeg;  // "start_deg" given as one number
  ObjectiveFormulation formulation;  // F = -C_T (C_P, -eta), angles in degrees
  int report_iprint = 3;             // IPRINT of the legacy-format report file (printing only)
  std::vector<DesignConstraint> constraints;  // "constraints" (design_constraints.hpp); empty: side constraints only
  int fd_threads = 0;                // threads of CONMIN's parallel finite-difference gradient (0 = one per variable, capped by the hardware)
  // After the run, the first-order check of the final point (conmin::check_final_point: 1 + 2 NDV
  // more analyses, not in the history); `propopt optimize` sets it, the reproduction does not.
  bool check_final_point = false;
};

// {"conmin": {"ITMAX": 40, "DELFUN": 1e-5, ...}, "start_deg": [0, 0] (one per free angle) or 10 (every
//  free angle, -90..90), "objective_scale": 1, "angle_unit": "deg" | "rad", "report_iprint": 3,
//  "fd_threads": 0, "constraints": [...]}; every key optional, unknown keys and legacy names rejected
// (InputError naming the key path).
// allow_large (`--allow-large`): accept conmin N1..N5 whose work arrays exceed limits::kMaxWorkBytes.
OptimizationSettings read_optimization_settings(const nlohmann::json& block,
                                                const std::string& where = "optimization", bool allow_large = false);
// The same reader on settings already made: the keys the block gives replace theirs, the others stay
// (read_optimization_settings starts from the defaults; optimize_settings_edit.hpp edits one key).
void read_optimization_settings_into(OptimizationSettings& settings, const nlohmann::json& block,
                                     const std::string& where = "optimization", bool allow_large = false);

// The start angles for `variables` free angles (the settings' start_deg, or start_every_deg for each);
// throws InputError if start_deg has the wrong count or leaves -90..90.
std::vector<double> start_angles(const OptimizationSettings& settings, std::size_t variables);

// The settings as JSON (for result.json), legacy names for the CONMIN controls that were set.
nlohmann::json to_json(const OptimizationSettings& settings);

}  // namespace propopt
