// The one CSV splitter of propopt's input files (geometry stations, section tables, the paper's
// tables): comma-separated; a field may be "quoted" (with "" for a quote inside, kept verbatim);
// an unquoted field is trimmed of blanks; carriage returns are dropped; a trailing comma gives an
// empty field.
#pragma once

#include <string>
#include <vector>

namespace propopt {

std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace propopt
