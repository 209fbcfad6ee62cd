#include "propopt/studies/paper/hypotheses.hpp"


#include "propopt/base/errors.hpp"

namespace propopt {
namespace {

std::vector<UnknownSetting> make_settings() {
  using V = SettingValue;
  return {
      {"ply_order", "laminate.order", {V(std::string("midplane_first"))}, false,
       "the paper writes [0/90/theta]s without saying which ply is on the face"},
      {"datum_offset_deg", "propeller.datum_offset_deg", {V(-2.0), V(2.0)}, false,
       "beta 'of the chord' (paper) against the flat face (TR 640 practice): the Clark Y's chord line is 2.0 deg "
       "nose-up of its face"},
      {"inflow", "analysis.inflow", {V(std::string("kinematic"))}, false,
       "the paper's Eqs. (2)-(3) have no induced velocity; momentum theory is the default"},
      {"chordwise_thickness", "structure.chordwise_thickness", {V(std::string("uniform")), V(std::string("parabolic"))}, false,
       "the paper's 'variable thickness plate' gives no chordwise shape"},
      {"thickness_scale", "structure.thickness_scale", {V(0.8), V(1.25)}, false,
       "the t/c column of the proxy is assumed, not digitized (+-25 %)"},
      {"rpm", "operating.rpm", {V(700.0), V(1300.0), V(1600.0)}, false,
       "the paper gives no rpm; the loads scale with n^2 at fixed J"},
      {"pitch_axis_over_c", "structure.pitch_axis_over_c", {V(0.25), V(0.4)}, false,
       "the pitch axis sets the load's lever arm; not given (quarter chord to 40 %)"},
      {"centrifugal_stiffening", "aeroelastic.centrifugal_stiffening", {V(true)}, false,
       "the paper does not mention the spanwise tension of the rotating blade"},
      {"tip_loss", "analysis.tip_loss", {V(false)}, false,
       "the paper's blade element theory may have no Prandtl tip loss"},
      {"chord_scale", "propeller.chord_scale", {V(0.9), V(1.1)}, true,
       "calibrated; +-10 % around the case's value (sets the chord and the plate thickness)"},
      {"cd_scale", "airfoil.cd_scale", {V(0.8), V(1.25)}, true,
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

SettingValue varied_value(const Case& c, const UnknownSetting& s, const SettingValue& value) {
  if (!s.relative) return value;
  const double* factor = std::get_if<double>(&value);
  if (!factor) throw InputError(s.key + " must be a number to be varied relatively");
  return number_setting(c, s.key) * *factor;
}

}  // namespace propopt
