// The outputs of `propopt study search`, all or nothing through the one writer (atomic_output.hpp):
//   DIR/search.csv  one row per combination: combination, settings, fitted, fit_residual,
//                   scored_within_tolerance, value_equivalent_within, scored_total, status,
//                   value_equivalent_total, per table of the space tableT_within, tableT_scored,
//                   tableT_value_equivalent, tableT_value_scored, then per optimization the computed
//                   theta1_deg[, theta2_deg], optimum, initial and at_published (the model at the
//                   paper's angles); a failed combination's numbers are empty;
//   DIR/search.md   the ten best, the chance baseline and the held-out selection, what counts as
//                   explaining the paper, the main effect of each setting level, the published
//                   numbers no combination reaches, the pairs no single combination reaches together;
//   DIR/score_distribution.png, DIR/main_effects.png (gnuplot; the .dat/.gp beside them).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "propopt/studies/search/search_select.hpp"

namespace propopt {

struct SearchReport {
  std::string space_file;  // as given (named in search.md)
  const SearchSpace* space = nullptr;
  const SearchRunSettings* settings = nullptr;
  const std::vector<CombinationRecord>* records = nullptr;  // in combination order
  const SearchAnalysis* analysis = nullptr;
  const PaperTables* paper = nullptr;
};

std::string search_csv(const SearchReport& r);
std::string search_md(const SearchReport& r);

// Writes the three files and the images into DIR (an OutputDir open on it); returns plot warnings.
std::vector<std::string> write_search(const SearchReport& r, const std::filesystem::path& out, bool figures);

}  // namespace propopt
