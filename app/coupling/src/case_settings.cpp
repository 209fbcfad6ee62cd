// Typed edits of a Case by key path (case_settings.hpp).
#include "propopt/coupling/case_settings.hpp"

#include <cstdio>
#include <functional>
#include <map>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/common/number_text.hpp"
#include "propopt/coupling/case_keys.hpp"

namespace propopt {
namespace {

double as_number(const SettingValue& v, const std::string& key) {
  if (const double* d = std::get_if<double>(&v)) return *d;
  throw InputError(key + " must be a number");
}

bool as_bool(const SettingValue& v, const std::string& key) {
  if (const bool* b = std::get_if<bool>(&v)) return *b;
  throw InputError(key + " must be true or false");
}

const std::string& as_name(const SettingValue& v, const std::string& key) {
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  throw InputError(key + " must be a string");
}

struct Accessor {
  std::function<SettingValue(const Case&)> get;
  std::function<void(Case&, const SettingValue&, const std::string&)> set;
};

// The number of an edit, checked against its key's range in the table of case keys.
double checked_number(const SettingValue& v, const std::string& key) {
  const double x = as_number(v, key);
  check_key_value(case_key(key), x, key);
  return x;
}

// A number field with its allowed range.
template <class Field>
Accessor number_field(Field field) {
  return {[field](const Case& c) -> SettingValue { return field(c); },
          [field](Case& c, const SettingValue& v, const std::string& key) { field(c) = checked_number(v, key); }};
}

template <class Field>
Accessor bool_field(Field field) {
  return {[field](const Case& c) -> SettingValue { return field(c); },
          [field](Case& c, const SettingValue& v, const std::string& key) { field(c) = as_bool(v, key); }};
}

const std::map<std::string, Accessor>& accessors() {
  static const std::map<std::string, Accessor> table = {
      {"operating.rpm", number_field([](auto& c) -> auto& { return c.operating.rpm; })},
      {"propeller.chord_scale", number_field([](auto& c) -> auto& { return c.propeller.chord_scale; })},
      {"propeller.datum_offset_deg",
       number_field([](auto& c) -> auto& { return c.propeller.datum_offset_deg; })},
      {"structure.thickness_scale",
       number_field([](auto& c) -> auto& { return c.structure.thickness_scale; })},
      {"structure.pitch_axis_over_c",
       number_field([](auto& c) -> auto& { return c.structure.pitch_axis_over_c; })},
      {"analysis.tip_loss", bool_field([](auto& c) -> auto& { return c.analysis.tip_loss; })},
      {"aeroelastic.centrifugal_stiffening", bool_field([](auto& c) -> auto& { return c.aeroelastic.centrifugal_stiffening; })},
      {"airfoil.cd_scale",
       {[](const Case& c) -> SettingValue { return c.cd_scale.value_or(1.0); },
        [](Case& c, const SettingValue& v, const std::string& key) {
          c.set_cd_scale(checked_number(v, key));
        }}},
      {"airfoil.cd_polar_k",
       {[](const Case& c) -> SettingValue { return c.cd_polar_k; },
        [](Case& c, const SettingValue& v, const std::string& key) {
          c.set_cd_polar(checked_number(v, key), c.cd_polar_cl0);
        }}},
      {"airfoil.cd_polar_cl0",
       {[](const Case& c) -> SettingValue { return c.cd_polar_cl0; },
        [](Case& c, const SettingValue& v, const std::string& key) {
          c.set_cd_polar(c.cd_polar_k, checked_number(v, key));
        }}},
      {"analysis.inflow",
       {[](const Case& c) -> SettingValue { return std::string(bem::to_string(c.analysis.inflow)); },
        [](Case& c, const SettingValue& v, const std::string& key) {
          try {
            c.analysis.inflow = bem::inflow_from_string(as_name(v, key));
          } catch (const std::invalid_argument& e) {
            throw InputError(key + ": " + e.what());
          }
        }}},
      {"laminate.stack",
       {[](const Case& c) -> SettingValue { return c.laminate_stack; },
        [](Case& c, const SettingValue& v, const std::string& key) {
          try {
            c.set_laminate(as_name(v, key));
          } catch (const InputError& e) {
            throw InputError(key + ": " + e.what());
          }
        }}},
      {"laminate.order",
       {[](const Case& c) -> SettingValue { return std::string(to_string(c.ply_order)); },
        [](Case& c, const SettingValue& v, const std::string& key) { c.set_ply_order(ply_order_from(as_name(v, key), key)); }}},
      {"structure.chordwise_thickness",
       {[](const Case& c) -> SettingValue { return std::string(to_string(c.structure.chordwise_thickness)); },
        [](Case& c, const SettingValue& v, const std::string& key) {
          c.structure.chordwise_thickness = chordwise_thickness_from(as_name(v, key), key);
        }}},
  };
  return table;
}

constexpr std::string_view kValuesPrefix = "laminate.values.";

// "laminate.values.theta" -> the index of theta in the case's laminate.
std::size_t laminate_variable(const Case& c, const std::string& key) {
  return c.laminate_variable_index(key.substr(kValuesPrefix.size()), key);
}

const Accessor& accessor(const std::string& key) {
  const auto it = accessors().find(key);
  if (it != accessors().end()) return it->second;
  std::string list;
  for (const auto& k : editable_keys()) list += (list.empty() ? "" : ", ") + k;
  throw InputError("case setting '" + key + "' cannot be edited (editable: " + list + ")");
}

bool is_laminate_value(const std::string& key) { return key.rfind(kValuesPrefix, 0) == 0; }

}  // namespace

const std::vector<std::string>& editable_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& [key, a] : accessors()) k.push_back(key);
    k.push_back(std::string(kValuesPrefix) + "<variable>");
    return k;
  }();
  return keys;
}

SettingValue setting_of(const Case& c, const std::string& key) {
  if (is_laminate_value(key)) return c.laminate_values.at(laminate_variable(c, key));
  return accessor(key).get(c);
}

double number_setting(const Case& c, const std::string& key) { return as_number(setting_of(c, key), key); }

void apply_setting(Case& c, const CaseSetting& setting) {
  if (is_laminate_value(setting.key)) {
    const std::size_t i = laminate_variable(c, setting.key);
    const double x = as_number(setting.value, setting.key);
    check_key_value(case_key("laminate.values.<variable>"), x, setting.key);
    c.laminate_values[i] = x;
  } else {
    accessor(setting.key).set(c, setting.value, setting.key);
  }
  c.validate();
}

std::string setting_text(const SettingValue& value) {
  if (const double* d = std::get_if<double>(&value)) return propopt_common::shown_number(*d);
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  return std::get<std::string>(value);
}

}  // namespace propopt
