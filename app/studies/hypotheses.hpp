// The unknowns of the reproduction, as named case settings, each with the range the sensitivity
// study (`propopt study sensitivity`) varies it over, one at a time around a baseline case. Every
// entry is documented in reference/ASSUMPTIONS.md ("Model hypotheses") with its reason and source.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibration.hpp"  // set_case_value, case_key_pointer

namespace propopt {

struct UnknownSetting {
  std::string name;                   // as sensitivity.csv's `setting` column writes it
  std::string key;                    // dotted case key path
  std::vector<nlohmann::json> values; // the values tried (the baseline's own value is the reference)
  bool relative = false;              // values multiply the baseline's value (calibrated settings)
  nlohmann::json fallback;            // the reader's default when the case does not set the key
  std::string why;                    // one line: why it is unknown and why this range
};

// In the order of the report's tables.
const std::vector<UnknownSetting>& unknown_settings();
const UnknownSetting& unknown_setting(const std::string& name);  // throws InputError listing the names

// The value a setting takes in a case (the key's value, else the fallback), and the value a
// sensitivity run writes: `value` itself, or value x baseline for a relative setting.
nlohmann::json setting_value(const nlohmann::json& case_json, const UnknownSetting& s);
nlohmann::json varied_value(const nlohmann::json& case_json, const UnknownSetting& s, const nlohmann::json& value);

// "0.8", "midplane_first", "true": the value as sensitivity.csv writes it.
std::string value_text(const nlohmann::json& value);

}  // namespace propopt
