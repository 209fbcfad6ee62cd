// Design constraints of a ply-angle optimization: the "constraints" list of a case's
// "optimization" block and the equivalent `propopt optimize` flags, read into typed constraints,
// and their normalisation into CONMIN's form g <= 0 (feasible), each of order one so that CONMIN's
// constraint thickness CT = -0.1 means "within 10 % of the bound":
//   tsai_wu        FI_TW * SF - 1            (largest Tsai-Wu index of any ply, at most 1/SF)
//   max_stress     FI_MS * SF - 1            (largest max-stress index of any ply, at most 1/SF)
//   tip_deflection |w_tip| / w_max - 1        (tip deflection at most w_max, metres)
//   thrust         1 - C_T / C_T,min          (C_T at least a value, or at least the metal blade's)
//   frequency      1 - f_1 / ((1 + m) k B n)  (first natural frequency at least a margin m above
//                                              the k-th multiple of the blade-passing frequency B n,
//                                              n = rpm/60)
// None of them is linear in the ply angles (the ply stiffness is a trigonometric function of the
// angles), so every one is passed to CONMIN with ISC = 0 (nonlinear; CT, not CTL, applies).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace propopt {

enum class ConstraintKind { tsai_wu, max_stress, tip_deflection, thrust, frequency };

const char* to_string(ConstraintKind kind);  // the case-file "type": "tsai_wu", ...

struct DesignConstraint {
  ConstraintKind kind = ConstraintKind::tsai_wu;
  std::string source;          // where it was given: "optimization.constraints[0]" or the flag
  double safety_factor = 1.0;  // tsai_wu, max_stress: index <= 1 / safety_factor (> 0)
  double max_deflection_m = 0.0;  // tip_deflection (> 0)
  // thrust: a value (> 0), or the metal blade's C_T at the same operating point (resolved by the
  // caller before the run, resolve_bounds).
  std::optional<double> min_CT;
  bool min_CT_is_metal = false;
  double margin = 0.1;         // frequency: f_1 >= (1 + margin) k B n, margin in [0, 10]
  int per_rev = 1;             // frequency: k, the multiple of the blade-passing frequency (1..20)
  double required_hz = 0.0;    // frequency: (1 + margin) k B n (resolve_bounds)

  std::string name() const;    // "tsai_wu <= 1/1.5", "C_T >= metal (0.0525)", ...
  bool needs_strengths() const { return kind == ConstraintKind::tsai_wu || kind == ConstraintKind::max_stress; }
  bool needs_density() const { return needs_strengths() || kind == ConstraintKind::frequency; }
};

// Reads optimization["constraints"] (absent: none). Each entry is an object with "type" one of
// tsai_wu, max_stress, tip_deflection, thrust, frequency and its bound:
//   {"type": "tsai_wu", "safety_factor": 1.5}            (also max_stress; safety_factor > 0, default 1)
//   {"type": "tip_deflection", "max_m": 0.05}            (> 0)
//   {"type": "thrust", "min_CT": 0.05} or {"min_CT": "metal"}
//   {"type": "frequency", "margin": 0.1, "per_rev": 1}   (margin in [0, 10], per_rev integer 1..20)
// Throws InputError naming the field and its allowed range. `where` names the block.
std::vector<DesignConstraint> read_design_constraints(const nlohmann::json& optimization_block,
                                                      const std::string& where = "optimization");

// The command-line flags of `propopt optimize` (NaN / empty = not given), validated with the
// same ranges, messages naming the flag.
struct ConstraintFlags {
  std::optional<double> tsai_wu_sf, max_stress_sf, max_tip_deflection_m;
  std::string min_CT;  // a number or "metal"
  std::optional<double> frequency_margin;
  std::optional<int> per_rev;
};
std::vector<DesignConstraint> constraints_from_flags(const ConstraintFlags& flags);

// What the constraints need of the case: strengths for tsai_wu / max_stress, material.density
// for those (centrifugal load) and frequency. Throws InputError naming the missing field.
void check_case_supports(const std::vector<DesignConstraint>& constraints, bool has_strengths, bool has_density);

// Fixes the bounds that depend on the operating point: C_T of the metal blade, B n in Hz.
void resolve_bounds(std::vector<DesignConstraint>& constraints, double metal_CT, int blades, double rpm);

// The responses of one design the constraints are about.
struct DesignResponses {
  double tsai_wu = 0.0, max_stress = 0.0;  // largest failure indices over every ply and Gauss point
  double tip_deflection_m = 0.0;           // w of the outermost blade element at the pitch axis
  double CT = 0.0;
  double first_frequency_hz = 0.0;
};

double response_value(const DesignConstraint& c, const DesignResponses& r);  // FI, |w|, C_T or f_1
double bound_value(const DesignConstraint& c);                                // 1/SF, w_max, C_T,min, f_req
double normalized_g(const DesignConstraint& c, const DesignResponses& r);     // CONMIN's g (<= 0 feasible)

}  // namespace propopt
