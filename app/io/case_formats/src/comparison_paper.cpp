#include "propopt/case_formats/comparison_paper.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

#include "propopt/base/errors.hpp"
#include "propopt/formats/csv.hpp"
#include "propopt/formats/input_file.hpp"
#include "propopt/formats/reference_data.hpp"

namespace propopt {
namespace {

// The leading number of a field ("15 (text) / 25 (likely)" -> 15); nullopt for an empty field.
std::optional<double> leading_number(const std::string& field, const std::string& where) {
  const auto begin = field.find_first_not_of(' ');
  if (begin == std::string::npos) return std::nullopt;
  double value = 0.0;
  const char* first = field.data() + begin;
  const auto [ptr, ec] = std::from_chars(first, field.data() + field.size(), value);
  if (ec != std::errc() || ptr == first) throw InputError(where + ": '" + field + "' is not a number");
  return value;
}

double required_number(const std::string& field, const std::string& where) {
  const auto v = leading_number(field, where);
  if (!v) throw InputError(where + " is empty");
  return *v;
}

}  // namespace

PaperTables parse_paper_tables(const std::string& csv_text) {
  std::istringstream in(csv_text);
  std::string line;
  std::vector<std::string> header;
  PaperTables tables;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    auto fields = split_csv_line(line);
    if (header.empty()) {
      header = fields;
      continue;
    }
    if (fields.size() != header.size())
      throw InputError("paper-tables.csv line " + std::to_string(line_number) + ": " +
                       std::to_string(fields.size()) + " fields, the header has " + std::to_string(header.size()));
    auto col = [&](const std::string& name) -> const std::string& {
      for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return fields[i];
      throw InputError("paper-tables.csv: column '" + name + "' is missing");
    };
    auto where = [&](const std::string& name) {
      return "paper-tables.csv line " + std::to_string(line_number) + " column " + name;
    };
    PaperRow row;
    row.table = col("table");
    row.objective = col("objective");
    row.J = required_number(col("J"), where("J"));
    row.beta075_text = col("beta075_deg");
    row.beta075_deg = leading_number(row.beta075_text, where("beta075_deg"));
    row.laminate = col("laminate");
    row.theta1_deg = leading_number(col("theta1_opt_deg"), where("theta1_opt_deg"));
    row.theta2_deg = leading_number(col("theta2_opt_deg"), where("theta2_opt_deg"));
    row.optimum = leading_number(col("optimum_value"), where("optimum_value"));
    row.initial = leading_number(col("initial_value"), where("initial_value"));
    row.quantity = col("quantity");
    row.pct_change_printed = leading_number(col("pct_change_printed"), where("pct_change_printed"));
    row.pct_change_recomputed = leading_number(col("pct_change_recomputed"), where("pct_change_recomputed"));
    row.notes = col("notes");
    tables.rows.push_back(std::move(row));
  }
  if (header.empty()) throw InputError("paper-tables.csv has no header line");
  return tables;
}

PaperTables load_paper_tables(const std::filesystem::path& path) {
  return parse_paper_tables(read_input_file(path, "the paper's tables"));
}

std::filesystem::path default_paper_tables_path() {
  return reference_dir() / "paper-tables.csv";
}

const PaperRow& PaperTables::optimization(const std::string& table, const std::string& objective) const {
  for (const auto& row : rows)
    if (row.table == table && row.objective == objective) return row;
  throw InputError("paper-tables.csv has no row for table " + table + ", objective '" + objective + "'");
}

std::vector<const PaperRow*> PaperTables::figure5() const {
  std::vector<const PaperRow*> out;
  for (const auto& row : rows)
    if (row.table == "fig5") out.push_back(&row);
  return out;
}

}  // namespace propopt
