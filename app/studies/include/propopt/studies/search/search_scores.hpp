// The scores of a combination on the numbers its fit targets do not determine:
//  - within tolerance: the +-3 deg / +-3 % score of `propopt reproduce` (variant_score.hpp), with
//    its rules (fit-determined numbers and rows without a significant optimum left out);
//  - value-equivalent: a published optimum counts when our model's objective at the published
//    angles is within the run's stopping threshold max(DABFUN, DELFUN |F|) of our own (best) optimum:
//    where the objective is flat along an angle a 3 deg window says nothing, but a point CONMIN
//    could not tell from its optimum is as good an answer as the optimum itself. One per
//    optimization with a significant optimum and published angles.
// A score is computed from the record alone, against the paper or a null draw (search_null.hpp).
#pragma once

#include <string>
#include <vector>

#include "propopt/studies/paper/variant_score.hpp"
#include "propopt/studies/paper/variants.hpp"
#include "propopt/studies/search/search_run.hpp"
#include "propopt/studies/search/search_space.hpp"

namespace propopt {

// true when `at_published` is no worse than `best` by more than `threshold` (NaN: false).
bool value_equivalent(bool maximize, double best, double at_published, double threshold);

struct ValueEquivalence {
  std::string table, objective;
  bool scored = false, within = false;
};

struct CombinationScore {
  std::vector<ScoredNumber> numbers;         // every Table 1-3 number, scored or left out
  std::vector<ValueEquivalence> optima;      // one per optimization
  int within = 0, total = 0;                 // within tolerance / scored
  int value_within = 0, value_total = 0;     // value-equivalent / scored optima
};

// The Table 1-3 numbers the space's fit stages determine (the metal values of fitted states).
std::vector<DeterminedNumber> search_determined_numbers(const SearchSpace& space, const PaperTables& paper,
                                                        double table1_beta75_deg);

// Scores an ok record against `paper` (the real one: draw = -1, the model at the published angles;
// a null draw d: null_paper(..., d) and the model at that draw's angles).
CombinationScore score_combination(const CombinationRecord& record, const PaperTables& paper, int draw,
                                   const std::vector<DeterminedNumber>& determined, const ScoreTolerances& tol = {});

// Within / scored over the numbers of some tables (`in`: those in `tables`; else those not in it):
// the two scores of the held-out selection.
struct Tally {
  int within = 0, total = 0;
  double fraction() const { return total > 0 ? static_cast<double>(within) / total : 0.0; }
};
Tally tally(const CombinationScore& s, const std::vector<std::string>& tables, bool in, bool value_equivalent_score);

}  // namespace propopt
