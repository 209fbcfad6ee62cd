// The unknowns of the reproduction, as named case settings, each with the range the sensitivity
// study (`propopt study sensitivity`) varies it over, one at a time around a baseline case. Every
// entry is documented in reference/ASSUMPTIONS.md ("Model hypotheses") with its reason and source.
#pragma once

#include <string>
#include <vector>

#include "propopt/coupling/case_settings.hpp"

namespace propopt {

struct UnknownSetting {
  std::string name;                   // as sensitivity.csv's `setting` column writes it
  std::string key;                    // dotted case key path (case_settings.hpp)
  std::vector<SettingValue> values;   // the values tried (the baseline's own value is the reference)
  bool relative = false;              // values multiply the baseline's value (calibrated settings)
  std::string why;                    // one line: why it is unknown and why this range
};

// In the order of the report's tables.
const std::vector<UnknownSetting>& unknown_settings();
const UnknownSetting& unknown_setting(const std::string& name);  // throws InputError listing the names

// The value a sensitivity run sets: `value` itself, or value x the case's value for a relative setting.
SettingValue varied_value(const Case& c, const UnknownSetting& s, const SettingValue& value);

}  // namespace propopt
