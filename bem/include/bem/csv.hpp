// Splitting one line of the module's simple CSV data files (geometry stations, section tables):
// comma-separated, no quoting, each cell trimmed of blanks; a trailing comma gives an empty cell.
#pragma once

#include <string>
#include <vector>

namespace bem {

std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace bem
