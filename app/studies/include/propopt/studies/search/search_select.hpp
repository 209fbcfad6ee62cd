// What the search's scores say, with selection counted as fitting: picking the best of N
// combinations reads the scored numbers, so the best score alone overstates. Beside it:
//  - held-out selection: for each table T, the combination best on T's numbers, scored on the other
//    tables' numbers (it was neither fitted to nor chosen on them); with three tables also the
//    reverse, the best on the other tables' numbers scored on T's;
//  - the chance baseline: the same search scored against the random papers of search_null.hpp, the
//    best score and the held-out score each draw gives (their null distribution).
// A combination counts as explaining the paper only where its held-out score beats every draw's
// held-out score (strictly: with D draws, a chance of at most 1/(D+1) under the null).
// Both scores are analysed: within tolerance (+-3 deg / +-3 %) and value-equivalent.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "propopt/studies/search/search_scores.hpp"

namespace propopt {

enum class ScoreKind { within_tolerance, value_equivalent };
const char* to_string(ScoreKind k);

// A combination's within/scored per table ("1", "2", "3") and kind, against one paper.
struct TableTallies {
  Tally by[3][2];  // [table - 1][kind]
  Tally over(const std::vector<std::string>& tables, bool in, ScoreKind kind) const;
};

struct HeldOut {
  ScoreKind kind = ScoreKind::within_tolerance;
  std::vector<std::string> chosen_on;    // {"2"}, or with three tables also the reverse: {"1", "3"}
  std::vector<std::string> scored_on;    // the other tables of the space
  std::size_t chosen = 0;                // the combination (index)
  Tally on_choice, held_out;             // its score on T, on the others
  std::vector<double> null_held_out;     // per draw: the held-out fraction of that draw's choice
  std::vector<double> all_held_out;      // every ok combination's held-out fraction (does choosing help?)
  std::size_t rank_held_out = 0;         // combinations strictly better than the chosen one held out
  bool beats_null = false;               // held_out.fraction() > every null_held_out (and draws > 0)
  // Against the reference combination (SearchAnalysis::reference) on the same held-out numbers:
  // those of the held-out tables that both scored (a row can be left out for one and not the other).
  Tally reference_held_out;              // the reference's own held-out score
  int same_numbers = 0;                  // the held-out numbers both scored
  int chosen_within = 0, reference_within = 0;  // within of the chosen and of the reference among them
  bool beats_reference = false;          // chosen_within > reference_within
};

struct NullBest {
  ScoreKind kind = ScoreKind::within_tolerance;
  std::size_t best = 0;
  Tally real;                      // the best combination's score against the paper
  std::vector<double> draw_best;   // per draw: the best fraction any combination reaches
};

struct SearchAnalysis {
  std::optional<std::size_t> reference;      // the case's own combination (case_combination), when ok
  std::vector<std::size_t> ok;               // the combinations with status ok, by index
  std::vector<CombinationScore> scores;      // against the paper, one per record (empty when not ok)
  std::vector<std::vector<TableTallies>> tallies;  // [draw + 1][record]: draw -1 is the paper
  std::vector<std::size_t> ranking;          // record positions, best first
  std::vector<HeldOut> held_out;             // per kind, per table of the space
  std::vector<NullBest> null_best;           // per kind
};

// Records in combination order (records[i].index == i); `reference`: the case's own combination
// (search_space.hpp case_combination), compared with every held-out choice.
SearchAnalysis analyse_search(const std::vector<CombinationRecord>& records, const PaperTables& paper,
                              const SearchSpace& space, const SearchRunSettings& settings,
                              std::optional<std::size_t> reference = std::nullopt);

}  // namespace propopt
