// Typed edits of a Case by the case file's key path ("operating.rpm", "laminate.order", ...): what
// command-line overrides, calibrations, hypotheses and sensitivity runs change. An edit sets the
// typed field and re-validates the case; nothing is re-read or re-parsed.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "propopt/coupling/case.hpp"

namespace propopt {

// The value of a setting: a number, a switch, or a name ("midplane_first", "kinematic").
using SettingValue = std::variant<double, bool, std::string>;

struct CaseSetting {
  std::string key;  // dotted key path of the case file
  SettingValue value;
};

// The keys that can be edited: operating.rpm, propeller.chord_scale, propeller.datum_offset_deg,
// airfoil.cd_scale, airfoil.cd_polar_k, airfoil.cd_polar_cl0, analysis.inflow, analysis.tip_loss, laminate.stack, laminate.order,
// laminate.values.<variable>, structure.chordwise_thickness, structure.thickness_scale,
// structure.pitch_axis_over_c, aeroelastic.centrifugal_stiffening.
const std::vector<std::string>& editable_keys();

// The setting's value in the case (the reader's default when the case file does not set it).
SettingValue setting_of(const Case& c, const std::string& key);  // throws InputError for an unknown key
double number_setting(const Case& c, const std::string& key);   // throws InputError unless a number

// Sets the field and re-validates; InputError naming the key and the allowed range or names.
void apply_setting(Case& c, const CaseSetting& setting);

// "0.8", "midplane_first", "true": a value as the studies' CSV files write it.
std::string setting_text(const SettingValue& value);

}  // namespace propopt
