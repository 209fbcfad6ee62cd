// report.md's "Sensitivity" section of `propopt reproduce --sensitivity[=VARIANT]`: for each
// unknown of hypotheses.hpp, the values it was given and the swing (min and max change from the
// baseline) of each published quantity it moves, read from the same rows as DIR/sensitivity.csv.
#pragma once

#include <optional>
#include <string>

#include "propopt/common/number_text.hpp"
#include "propopt/studies/paper/sensitivity.hpp"

namespace propopt {

// The section (a "## Sensitivity" heading and its tables). Without a study: one line saying how
// to get it. `variant` is the baseline variant's name.
std::string sensitivity_section(const std::optional<SensitivityResult>& study, const std::string& variant);

// One cell: "low .. high" of swing_bars for (table, objective, quantity), with `format` (one number
// when low == high, e.g. a setting with one value tried); "n/a"
// when the setting never produced the quantity. Shared with the test.
std::string swing_cell(const std::vector<SensitivityRow>& rows, const std::string& setting, const std::string& table,
                       const std::string& objective, const std::string& quantity, propopt_common::NumberFormat format);

}  // namespace propopt
