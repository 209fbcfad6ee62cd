// The optimizer's own unknowns as typed settings by key path, as case_settings.hpp edits a Case:
// the paper gives neither its CONMIN controls, nor its start, nor its design-variable unit, so a
// study may vary them. An edit goes through the reader of the case file's "optimization" block
// (optimize_settings.hpp): applying a value gives the settings that reading it gives.
#pragma once

#include <string>
#include <vector>

#include "propopt/case_formats/optimize_settings.hpp"
#include "propopt/coupling/case_settings.hpp"  // CaseSetting, SettingValue

namespace propopt {

// "optimization.conmin.<OPTION>" for the CONMIN controls by legacy name, in COMMON /CNMN1/ order
// (DELFUN, DABFUN, FDCH, FDCHM, CT, CTMIN, CTL, CTLMIN, ALPHAX, ABOBJ1, THETA, PHI, NSCAL, LINOBJ,
// ITMAX, ITRM, ICNDIR: not IPRINT and NFDG, which print and pick the gradients, nor N1..N5 and
// CONSTANTS); "optimization.start_deg" (one number: every free angle starts there, -90..90),
// "optimization.angle_unit" ("deg" | "rad"), "optimization.objective_scale" (> 0).
const std::vector<std::string>& editable_optimization_keys();

// Sets the key's value, validated as read_optimization_settings validates it; InputError naming the
// key and the allowed range or names (or the editable keys, for an unknown key).
void apply_optimization_setting(OptimizationSettings& s, const CaseSetting& setting);

// The key's value in the settings: a CONMIN control as set (0: CONMIN's legacy default), the start
// of every angle, the unit's name, the scale. InputError for an unknown key, and for start_deg when
// the settings start the angles at different values (a list of the case file).
SettingValue optimization_setting_of(const OptimizationSettings& s, const std::string& key);

}  // namespace propopt
