// `propopt study sensitivity`: every unknown of hypotheses.hpp varied one at a time over its
// documented range around a baseline case, and its effect on every published quantity: the
// optimum angles, values and % changes of the nine optimizations of Tables 1-3 (CONMIN from its
// default start; no grid) and Fig. 5's metal C_T and composite C_T band at each J.
// DIR/sensitivity.csv (setting,value,table,objective,quantity,computed; the baseline's rows have
// setting "baseline") and DIR/tornado_<table>_<objective>.png (the % change) plus tornado_fig5.png.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "propopt/case_formats/comparison_paper.hpp"
#include "propopt/studies/optimize/optimize_case.hpp"

namespace propopt {

struct SensitivitySettings {
  CaseSource case_source;  // the case file, the command line's overrides, --allow-large
  std::filesystem::path paper_tables = default_paper_tables_path();
  std::vector<std::string> settings;   // names of hypotheses.hpp; empty = all
  std::string variant;                 // baseline = this variant's case (hypothesis + calibration); empty = the case
  double table1_beta75_deg = 25.0;     // as propopt reproduce
  int threads = 0;
  std::function<void(const std::string&)> progress;
};

struct SensitivityRow {
  std::string setting, value, table, objective, quantity;
  double computed = 0.0;
};

// The published quantities of one case: rows with setting/value empty; failures in words (an
// optimization whose analysis failed, a case the analysis rejects), never as numbers.
struct PublishedQuantities {
  std::vector<SensitivityRow> rows;
  std::vector<std::string> failures;
};
PublishedQuantities published_quantities(const OptimizationCase& c, const PaperTables& paper, double table1_beta75_deg,
                                         int threads);

struct SensitivityResult {
  std::string baseline;                // the case file
  std::vector<SensitivityRow> rows;
  std::vector<std::string> failures;   // "rpm = 1600: Table 2 max C_T: ..." 
  double seconds = 0.0;
};

SensitivityResult run_sensitivity(const SensitivitySettings& settings);
// The same on a case and tables already read (settings.case_source and paper_tables are not read
// again): what `propopt reproduce --sensitivity` runs beside its variants.
SensitivityResult run_sensitivity(const OptimizationCase& base, const PaperTables& paper, const SensitivitySettings& settings);
std::string sensitivity_csv(const std::vector<SensitivityRow>& rows);
// Writes DIR/sensitivity.csv and the tornado images (all or nothing for the CSV); returns plot warnings.
std::vector<std::string> write_sensitivity(const SensitivityResult& result, const std::filesystem::path& out,
                                           bool figures);

// The tornado images of `rows` in `out` (which exists): one per table and objective (% change) and
// tornado_fig5.png. Returns plot warnings. write_sensitivity and `propopt reproduce --sensitivity`.
std::vector<std::string> write_tornado_figures(const std::vector<SensitivityRow>& rows, const std::filesystem::path& out);

// The largest |change from the baseline| per setting of one (table, objective, quantity), largest
// first: the tornado's order, also used by the report.
struct SwingBar {
  std::string setting;
  double low = 0.0, high = 0.0;   // min and max of (computed - baseline) over the setting's values
};
std::vector<SwingBar> swing_bars(const std::vector<SensitivityRow>& rows, const std::string& table,
                                 const std::string& objective, const std::string& quantity);

}  // namespace propopt
