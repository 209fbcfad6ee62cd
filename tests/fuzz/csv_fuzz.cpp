// Fuzz target: the CSV inputs (app/io/formats/include/propopt/formats/csv.hpp and its readers). The same bytes go to
//   - the splitter and the number parser, line by line;
//   - the paper's tables (parse_paper_tables, from memory; reference/paper-tables.csv);
//   - a section table named by an "airfoil" block ("table", read_airfoil_block, as a case reads it);
//   - a station file named by a "propeller" block ("stations_csv", read_propeller).
// The last two take paths: the bytes are written to one scratch file.
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "fuzz_support.hpp"
#include "propopt/case_formats/bem_case.hpp"
#include "propopt/case_formats/comparison_paper.hpp"
#include "propopt/formats/csv.hpp"

namespace {

using nlohmann::json;

void split_every_line(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    for (const auto& field : propopt::split_csv_line(line)) (void)propopt::number_from_text(field);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(propopt::fuzz::bytes(data, size));
  split_every_line(text);
  propopt::fuzz::accepts([&] { (void)propopt::parse_paper_tables(text); });

  const auto file = propopt::fuzz::write_scratch("table.csv", text);
  const auto dir = file.parent_path();
  propopt::fuzz::accepts([&] {
    (void)propopt::read_airfoil_block(json{{"table", "table.csv"}, {"beyond_table", "flat_plate"}}, dir);
  });
  propopt::fuzz::accepts([&] {
    (void)propopt::read_propeller(json{{"diameter", 3.048}, {"blades", 2}, {"hub_radius_over_R", 0.2},
                                       {"stations_csv", "table.csv"}, {"beta_column", "beta_15_deg"}},
                                  dir);
  });
  return 0;
}
