#include "hypotheses.hpp"

#include <cstdio>

#include "calibration.hpp"
#include "errors.hpp"

namespace propopt {
namespace {

std::vector<UnknownSetting> make_settings() {
  using J = nlohmann::json;
  return {
      {"ply_order", "laminate.order", {J("midplane_first")}, false, J("outer_first"),
       "the paper writes [0/90/theta]s without saying which ply is on the face"},
      {"datum_offset_deg", "propeller.datum_offset_deg", {J(-2.0), J(2.0)}, false, J(0.0),
       "beta 'of the chord' (paper) against the flat face (TR 640 practice): the Clark Y's chord line is 2.0 deg "
       "nose-up of its face"},
      {"inflow", "analysis.inflow", {J("kinematic")}, false, J("momentum"),
       "the paper's Eqs. (2)-(3) have no induced velocity; momentum theory is the default"},
      {"chordwise_thickness", "structure.chordwise_thickness", {J("uniform"), J("parabolic")}, false, J("naca4"),
       "the paper's 'variable thickness plate' gives no chordwise shape"},
      {"thickness_scale", "structure.thickness_scale", {J(0.8), J(1.25)}, false, J(1.0),
       "the t/c column of the proxy is assumed, not digitized (+-25 %)"},
      {"rpm", "operating.rpm", {J(700), J(1300), J(1600)}, false, J(1000),
       "the paper gives no rpm; the loads scale with n^2 at fixed J"},
      {"pitch_axis_over_c", "structure.pitch_axis_over_c", {J(0.25), J(0.4)}, false, J(0.3),
       "the pitch axis sets the load's lever arm; not given (quarter chord to 40 %)"},
      {"centrifugal_stiffening", "aeroelastic.centrifugal_stiffening", {J(true)}, false, J(false),
       "the paper does not mention the spanwise tension of the rotating blade"},
      {"tip_loss", "analysis.tip_loss", {J(false)}, false, J(true),
       "the paper's blade element theory may have no Prandtl tip loss"},
      {"chord_scale", "propeller.chord_scale", {J(0.9), J(1.1)}, true, J(1.0),
       "calibrated; +-10 % around the case's value (sets the chord and the plate thickness)"},
      {"cd_scale", "airfoil.cd_scale", {J(0.8), J(1.25)}, true, J(1.0),
       "calibrated; -20/+25 % around the case's value (a lumped loss factor)"},
  };
}

}  // namespace

const std::vector<UnknownSetting>& unknown_settings() {
  static const std::vector<UnknownSetting> settings = make_settings();
  return settings;
}

const UnknownSetting& unknown_setting(const std::string& name) {
  std::string names;
  for (const auto& s : unknown_settings()) {
    if (s.name == name) return s;
    names += (names.empty() ? "" : ", ") + s.name;
  }
  throw InputError("--settings: '" + name + "' is not one of " + names);
}

nlohmann::json setting_value(const nlohmann::json& case_json, const UnknownSetting& s) {
  const auto ptr = case_key_pointer(s.key);
  return case_json.contains(ptr) ? case_json.at(ptr) : s.fallback;
}

nlohmann::json varied_value(const nlohmann::json& case_json, const UnknownSetting& s, const nlohmann::json& value) {
  if (!s.relative) return value;
  const nlohmann::json base = setting_value(case_json, s);
  if (!base.is_number() || !value.is_number()) throw InputError(s.key + " must be a number to be varied relatively");
  return base.get<double>() * value.get<double>();
}

std::string value_text(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number_float()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", value.get<double>());
    return buf;
  }
  return value.dump();
}

}  // namespace propopt
