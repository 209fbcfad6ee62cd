// The one CSV splitter of propopt's input files (geometry stations, section tables, the paper's
// tables): comma-separated; a field may be "quoted" (with "" for a quote inside, kept verbatim);
// an unquoted field is trimmed of blanks; carriage returns are dropped; a trailing comma gives an
// empty field.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace propopt {

std::vector<std::string> split_csv_line(const std::string& line);

// A whole field as a number (std::stod): nullopt when it is empty, not a number, out of the double
// range ("1e999"), or followed by anything else ("1.5x"). Callers add their own range checks.
std::optional<double> number_from_text(const std::string& text);

}  // namespace propopt
