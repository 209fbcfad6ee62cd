// One combination of the search: its settings written into the case, its fit stages in order, then
// the optimizations of the space's tables (`propopt reproduce`'s, without the sweep and the probes)
// and our model at the published angles and at every null draw's angles. What is kept is the
// record: enough to score the combination against the paper or any random paper afterwards
// (search_scores.hpp) without running anything again.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "propopt/case_formats/comparison_paper.hpp"
#include "propopt/studies/optimize/optimize_case.hpp"
#include "propopt/studies/search/search_null.hpp"
#include "propopt/studies/search/search_space.hpp"

namespace propopt {

// The computing options of a search (the command line's), the same for every combination.
struct SearchRunSettings {
  double table1_beta75_deg = 25.0;  // as propopt reproduce
  int landscape_points = 19;        // --grid: per axis over -90..90 (Tables 2, 3)
  int line_points = 61;             // --line: Table 1's one-variable line
  bool restart_from_grid_best = true;
  NullSettings null;
  bool reuse = true;  // off: --no-reuse (each combination fits and analyses alone: the same bytes, more work)
};

// One of the optimizations of a combination, in the quantity's units (C_T, C_P or eta).
struct RunRecord {
  std::string table, objective;     // "2", "max C_T"
  std::vector<double> theta_deg;    // CONMIN's optimum from the default start
  double optimum = 0.0;             // the quantity there
  double initial = 0.0;             // the metal blade's
  double best = 0.0;                // the best found: CONMIN, its restart from the grid's best, the grids
  double threshold = 0.0;           // CONMIN's stopping threshold max(DABFUN, DELFUN |F|), quantity units
  bool significant = true;          // the flat-objective rule (significance.hpp)
  double at_published = 0.0;        // our model at the paper's angles (NaN: not computed)
  std::vector<double> at_draws;     // ... at each null draw's angles
};

struct CombinationRecord {
  std::size_t index = 0;
  std::string settings;                                // combination_text
  std::vector<std::pair<std::string, double>> fitted;  // case key, fitted value, stage order
  double fit_residual = 0.0;   // RMS of every stage's final relative residuals (NaN: nothing fitted)
  std::string status = "ok";   // or why it failed
  std::vector<RunRecord> runs;  // in the order of paper_cases (empty unless ok)
  bool ok() const { return status == "ok"; }
};

// The fit stages of a space run on a case, in order: each stage's fitted case is the next one's start.
struct FitOutcome {
  OptimizationCase fitted;
  std::vector<std::pair<std::string, double>> values;  // case key, fitted value
  std::vector<double> residuals;                       // every stage's final residuals
  std::string failure;                                 // empty, or "calibration did not converge ..."
};
// Reads only the fit targets of the paper (the metal values, Fig. 5): the leakage test checks it.
FitOutcome run_fit_stages(const OptimizationCase& c, const std::vector<FitStage>& stages, const PaperTables& paper);

class SearchReuse;  // search_reuse.hpp

// Runs combination k on one thread. A combination the case rejects, a calibration that does not
// converge, an analysis that fails or diverges is a record with that status, not an exception
// (Interrupted is passed on). With `reuse`, the fits and the analysis of an earlier combination with
// the same analysis key are taken (the same bits: search_reuse.hpp), and the key released at the end.
CombinationRecord run_combination(const SearchSpace& space, std::size_t k, const OptimizationCase& base,
                                  const PaperTables& paper, const SearchRunSettings& settings,
                                  SearchReuse* reuse = nullptr);

}  // namespace propopt
