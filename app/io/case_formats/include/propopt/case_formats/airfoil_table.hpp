// The section table file of a case ("airfoil.table"): a CSV with a header line naming the columns
// t_over_c,alpha_deg,cl,cd[,cm]; lines starting with '#' are comments. Read into bem's rows.
#pragma once

#include <string>

#include "bem/section.hpp"

namespace propopt {

// Throws std::invalid_argument naming the file and the line (or the row the table rejects).
bem::TabulatedSection read_airfoil_table(const std::string& path, bem::TableSettings settings = {});

}  // namespace propopt
