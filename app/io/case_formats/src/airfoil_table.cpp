// Reader of the section table file (airfoil_table.hpp).
#include "propopt/case_formats/airfoil_table.hpp"

#include <sstream>
#include <stdexcept>
#include <vector>

#include "propopt/formats/csv.hpp"
#include "propopt/formats/input_file.hpp"

namespace propopt {

bem::TabulatedSection read_airfoil_table(const std::string& path, bem::TableSettings settings) {
  std::istringstream in(read_input_file(path, "airfoil table"));  // InputError for a folder, a device, a huge file
  std::string line;
  std::vector<std::string> header;
  std::vector<bem::TabulatedSection::Row> rows;
  int line_no = 0;
  int col_tc = -1, col_a = -1, col_cl = -1, col_cd = -1, col_cm = -1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    const auto cells = split_csv_line(line);
    const std::string where = path + ":" + std::to_string(line_no);
    if (header.empty()) {
      header = cells;
      for (std::size_t c = 0; c < header.size(); ++c) {
        const int ci = static_cast<int>(c);
        if (header[c] == "t_over_c") col_tc = ci;
        else if (header[c] == "alpha_deg") col_a = ci;
        else if (header[c] == "cl") col_cl = ci;
        else if (header[c] == "cd") col_cd = ci;
        else if (header[c] == "cm") col_cm = ci;
      }
      if (col_tc < 0 || col_a < 0 || col_cl < 0 || col_cd < 0)
        throw std::invalid_argument(where + ": header must name the columns t_over_c,alpha_deg,cl,cd[,cm]");
      continue;
    }
    if (cells.size() != header.size())
      throw std::invalid_argument(where + ": expected " + std::to_string(header.size()) + " values, found " +
                                  std::to_string(cells.size()));
    auto number = [&](int c) {
      const std::string& s = cells[static_cast<std::size_t>(c)];
      const std::optional<double> v = number_from_text(s);
      if (!v)
        throw std::invalid_argument(where + ": column " + header[static_cast<std::size_t>(c)] +
                                    " is not a number ('" + s + "')");
      return *v;
    };
    rows.push_back({number(col_tc), number(col_a), number(col_cl), number(col_cd), col_cm >= 0 ? number(col_cm) : 0.0});
  }
  if (header.empty()) throw std::invalid_argument(path + ": no header line");
  try {
    return bem::TabulatedSection(std::move(rows), settings);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

}  // namespace propopt
