// The paper's published numbers (Tables 1-3 and the Fig. 5 statements), read as data from
// reference/paper-tables.csv so that no published number is typed into code.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace propopt {

struct PaperRow {
  std::string table;                     // "1", "2", "3" or "fig5"
  std::string objective;                 // "max C_T", ... or a Fig. 5 statement ("metallic C_T", ...)
  double J = 0.0;
  std::string beta075_text;              // as printed; Table 1's reads "15 (text) / 25 (likely)"
  std::optional<double> beta075_deg;     // the leading number of beta075_text
  std::string laminate;
  std::optional<double> theta1_deg, theta2_deg, optimum, initial;
  std::string quantity;                  // "C_T", "C_P", "eta"
  std::optional<double> pct_change_printed, pct_change_recomputed;
  std::string notes;
};

struct PaperTables {
  std::vector<PaperRow> rows;
  // The row of an optimization table ("1", "2", "3") and objective ("max C_T"); throws InputError.
  const PaperRow& optimization(const std::string& table, const std::string& objective) const;
  std::vector<const PaperRow*> figure5() const;
};

// Parses the CSV (comment lines start with '#'; fields may be double-quoted). Throws InputError
// naming the line and column of anything malformed.
PaperTables parse_paper_tables(const std::string& csv_text);
PaperTables load_paper_tables(const std::filesystem::path& path);
// reference/paper-tables.csv of the source tree.
std::filesystem::path default_paper_tables_path();

}  // namespace propopt
