// Reading and normalising the design constraints (design_constraints.hpp).
#include "propopt/case_formats/design_constraints.hpp"

#include <cmath>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/coupling/case_keys.hpp"
#include "propopt/formats/csv.hpp"
#include "propopt/formats/json_block.hpp"

namespace propopt {
namespace {

using nlohmann::json;

// "tsai_wu, max_stress, tip_deflection, thrust, frequency": the words of the table of case keys.
const std::string kTypes = case_key("optimization.constraints[].type").allowed_text();

ConstraintKind kind_from(const std::string& text, const std::string& where) {
  if (text == "tsai_wu") return ConstraintKind::tsai_wu;
  if (text == "max_stress") return ConstraintKind::max_stress;
  if (text == "tip_deflection") return ConstraintKind::tip_deflection;
  if (text == "thrust") return ConstraintKind::thrust;
  if (text == "frequency") return ConstraintKind::frequency;
  throw InputError(where + " \"" + text + "\" is not a known constraint type (allowed: " + kTypes + ")");
}

// The checks shared by the case file and the flags; `where` is the field or flag.
double checked_safety_factor(double sf, const std::string& where) {
  if (!ranges::safety_factor.contains(sf))
    throw InputError(where + " must be in " + ranges::safety_factor.text() +
                     " (the failure index is held at most 1/safety factor; got " + number_text(sf) + ")");
  return sf;
}
double checked_deflection(double m, const std::string& where) {
  if (!ranges::tip_deflection_m.contains(m))
    throw InputError(where + " must be in " + ranges::tip_deflection_m.text() + " metres (got " + number_text(m) + ")");
  return m;
}
double checked_CT(double ct, const std::string& where) {
  if (!ranges::min_CT.contains(ct))
    throw InputError(where + " must be a C_T in " + ranges::min_CT.text() + " or \"metal\" (got " + number_text(ct) + ")");
  return ct;
}
double checked_margin(double m, const std::string& where) {
  if (!ranges::frequency_margin.contains(m))
    throw InputError(where + " must be in " + ranges::frequency_margin.text() +
                     " (a fraction above the blade-passing frequency; got " + number_text(m) + ")");
  return m;
}
int checked_per_rev(double k, const std::string& where) {
  if (!std::isfinite(k) || k != std::floor(k) || k < 1 || k > 20)
    throw InputError(where + " must be an integer in 1..20 (the multiple of the blade-passing frequency; got " +
                     number_text(k) + ")");
  return static_cast<int>(k);
}

// The keys an entry of this type may have besides "type" and "notes", from the table of case keys.
void allow_only(const json& entry, const std::string& where, const std::string& type) {
  std::set<std::string> keys = keys_of_block("optimization.constraints[]", kCoupledCase, type);
  keys.erase("type");
  keys.erase("notes");
  for (const auto& [key, value] : entry.items()) {
    if (key == "type" || key == "notes" || keys.count(key)) continue;
    std::string list = "type";
    for (const auto& k : keys) list += ", " + k;
    throw InputError("unknown key " + where + "." + key + " for a constraint of type " + type + " (allowed: " + list + ", notes)");
  }
}

DesignConstraint read_one(const json& json_entry, const std::string& where) {
  if (!json_entry.is_object()) throw InputError(where + " must be an object with a \"type\" (" + kTypes + ")");
  const JsonBlock entry(json_entry, where);
  if (!entry.has("type")) throw InputError(where + ".type is required (one of " + kTypes + ")");
  if (!entry.is_text("type")) throw InputError(where + ".type must be a string (one of " + kTypes + ")");
  DesignConstraint c;
  c.source = where;
  const std::string type = entry.text("type");
  c.kind = kind_from(type, where + ".type");
  switch (c.kind) {
    case ConstraintKind::tsai_wu:
    case ConstraintKind::max_stress:
      allow_only(json_entry, where, type);
      if (entry.has("safety_factor"))
        c.safety_factor = checked_safety_factor(entry.number("safety_factor"), entry.path("safety_factor"));
      break;
    case ConstraintKind::tip_deflection:
      allow_only(json_entry, where, type);
      if (!entry.has("max_m")) throw InputError(where + ".max_m is required (the largest tip deflection, metres, > 0)");
      c.max_deflection_m = checked_deflection(entry.number("max_m"), entry.path("max_m"));
      break;
    case ConstraintKind::thrust: {
      allow_only(json_entry, where, type);
      if (!entry.has("min_CT")) throw InputError(where + ".min_CT is required (a C_T in " + ranges::min_CT.text() + " or \"metal\")");
      if (entry.is_text("min_CT")) {
        if (entry.text("min_CT") != "metal")
          throw InputError(where + ".min_CT must be a C_T in " + ranges::min_CT.text() + " or \"metal\" (got \"" + entry.text("min_CT") + "\")");
        c.min_CT_is_metal = true;
      } else {
        c.min_CT = checked_CT(entry.number("min_CT"), entry.path("min_CT"));
      }
      break;
    }
    case ConstraintKind::frequency:
      allow_only(json_entry, where, type);
      if (entry.has("margin")) c.margin = checked_margin(entry.number("margin"), entry.path("margin"));
      if (entry.has("per_rev")) c.per_rev = checked_per_rev(entry.number("per_rev"), entry.path("per_rev"));
      break;
  }
  return c;
}

}  // namespace

const char* to_string(ConstraintKind kind) {
  switch (kind) {
    case ConstraintKind::tsai_wu: return "tsai_wu";
    case ConstraintKind::max_stress: return "max_stress";
    case ConstraintKind::tip_deflection: return "tip_deflection";
    case ConstraintKind::thrust: return "thrust";
    case ConstraintKind::frequency: return "frequency";
  }
  return "";
}

std::string DesignConstraint::name() const {
  switch (kind) {
    case ConstraintKind::tsai_wu: return "Tsai-Wu index <= 1/" + number_text(safety_factor);
    case ConstraintKind::max_stress: return "max-stress index <= 1/" + number_text(safety_factor);
    case ConstraintKind::tip_deflection: return "|tip deflection| <= " + number_text(max_deflection_m) + " m";
    case ConstraintKind::thrust:
      return min_CT_is_metal ? "C_T >= the metal blade's" + (min_CT ? " (" + number_text(*min_CT) + ")" : std::string())
                             : "C_T >= " + number_text(min_CT.value_or(0.0));
    case ConstraintKind::frequency:
      return "f_1 >= (1 + " + number_text(margin) + ") x " + std::to_string(per_rev) + " x blade-passing frequency";
  }
  return "";
}

std::vector<DesignConstraint> read_design_constraints(const json& block, const std::string& where) {
  std::vector<DesignConstraint> out;
  if (!block.is_object() || !block.contains("constraints")) return out;
  const json& list = block.at("constraints");
  const std::string key = where + ".constraints";
  if (!list.is_array()) throw InputError(key + " must be a list of constraint objects (types: " + kTypes + ")");
  for (std::size_t i = 0; i < list.size(); ++i) out.push_back(read_one(list[i], key + "[" + std::to_string(i) + "]"));
  return out;
}

namespace {

DesignConstraint given_by_flag(ConstraintKind kind, const char* flag) {
  DesignConstraint c;
  c.kind = kind;
  c.source = flag;
  return c;
}

}  // namespace

std::vector<DesignConstraint> constraints_from_flags(const ConstraintFlags& f) {
  std::vector<DesignConstraint> out;
  if (f.tsai_wu_sf) {
    DesignConstraint c = given_by_flag(ConstraintKind::tsai_wu, "--tsai-wu-sf");
    c.safety_factor = checked_safety_factor(*f.tsai_wu_sf, c.source);
    out.push_back(c);
  }
  if (f.max_stress_sf) {
    DesignConstraint c = given_by_flag(ConstraintKind::max_stress, "--max-stress-sf");
    c.safety_factor = checked_safety_factor(*f.max_stress_sf, c.source);
    out.push_back(c);
  }
  if (f.max_tip_deflection_m) {
    DesignConstraint c = given_by_flag(ConstraintKind::tip_deflection, "--max-tip-deflection");
    c.max_deflection_m = checked_deflection(*f.max_tip_deflection_m, c.source);
    out.push_back(c);
  }
  if (!f.min_CT.empty()) {
    DesignConstraint c = given_by_flag(ConstraintKind::thrust, "--min-CT");
    if (f.min_CT == "metal") {
      c.min_CT_is_metal = true;
    } else {
      const std::optional<double> v = number_from_text(f.min_CT);
      if (!v) throw InputError("--min-CT must be a C_T in " + ranges::min_CT.text() + " or \"metal\" (got \"" + f.min_CT + "\")");
      c.min_CT = checked_CT(*v, c.source);
    }
    out.push_back(c);
  }
  if (f.per_rev && !f.frequency_margin)
    throw InputError("--per-rev needs --frequency-margin (the frequency constraint's margin, in [0, 10])");
  if (f.frequency_margin) {
    DesignConstraint c = given_by_flag(ConstraintKind::frequency, "--frequency-margin");
    c.margin = checked_margin(*f.frequency_margin, c.source);
    if (f.per_rev) c.per_rev = checked_per_rev(*f.per_rev, "--per-rev");
    out.push_back(c);
  }
  return out;
}

void check_case_supports(const std::vector<DesignConstraint>& constraints, bool has_strengths, bool has_density) {
  for (const auto& c : constraints) {
    if (c.needs_strengths() && !has_strengths)
      throw InputError(c.source + " (" + to_string(c.kind) +
                       ") needs material.strengths {Xt, Xc, Yt, Yc, S12} in the case (Pa, each > 0)");
    if (c.needs_density() && !has_density)
      throw InputError(c.source + " (" + to_string(c.kind) + ") needs material.density in the case (kg/m^3, > 0): " +
                       (c.kind == ConstraintKind::frequency ? "the mass matrix" : "the centrifugal load") + " depends on it");
  }
}

void resolve_bounds(std::vector<DesignConstraint>& constraints, double metal_CT, int blades, double rpm) {
  for (auto& c : constraints) {
    if (c.kind == ConstraintKind::thrust && c.min_CT_is_metal) c.min_CT = metal_CT;
    if (c.kind == ConstraintKind::frequency) c.required_hz = (1.0 + c.margin) * c.per_rev * blades * rpm / 60.0;
  }
}

double response_value(const DesignConstraint& c, const DesignResponses& r) {
  switch (c.kind) {
    case ConstraintKind::tsai_wu: return r.tsai_wu;
    case ConstraintKind::max_stress: return r.max_stress;
    case ConstraintKind::tip_deflection: return std::abs(r.tip_deflection_m);
    case ConstraintKind::thrust: return r.CT;
    case ConstraintKind::frequency: return r.first_frequency_hz;
  }
  return 0.0;
}

double bound_value(const DesignConstraint& c) {
  switch (c.kind) {
    case ConstraintKind::tsai_wu:
    case ConstraintKind::max_stress: return 1.0 / c.safety_factor;
    case ConstraintKind::tip_deflection: return c.max_deflection_m;
    case ConstraintKind::thrust: return c.min_CT.value_or(std::nan(""));
    case ConstraintKind::frequency: return c.required_hz;
  }
  return 0.0;
}

double normalized_g(const DesignConstraint& c, const DesignResponses& r) {
  const double v = response_value(c, r);
  switch (c.kind) {
    case ConstraintKind::tsai_wu:
    case ConstraintKind::max_stress: return v * c.safety_factor - 1.0;  // FI SF - 1
    case ConstraintKind::tip_deflection: return v / c.max_deflection_m - 1.0;
    case ConstraintKind::thrust: return 1.0 - v / bound_value(c);       // 1 - C_T / C_T,min
    case ConstraintKind::frequency: return 1.0 - v / c.required_hz;     // 1 - f_1 / f_req
  }
  return 0.0;
}

}  // namespace propopt
