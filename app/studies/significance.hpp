// The flat-objective rule: is an optimum of our model significant, or is the objective so flat that
// CONMIN itself could not tell the difference? CONMIN stops when the objective changes, for ITRM
// iterations in a row, by less than DELFUN relative to |F| or less than DABFUN absolute (legacy
// default 0.001 |F0|, F0 = the objective at the start; reference/ASSUMPTIONS.md "CONMIN's
// controls"). A change below max(DABFUN, DELFUN |F|) is therefore below the resolution of the run.
// "No significant optimum" when either
//   (a) the objective's variation over the whole design space (max - min over the grid), or
//   (b) the optimum's improvement over the initial design (the paper's "initial": the metal blade;
//       signed: an "optimum" worse than the initial design improves by a negative amount)
// is below that threshold. Such a row is left out of every tally of signs or hits.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace propopt {

struct SignificanceInput {
  bool maximize = true;          // max C_T / max eta, or min C_P
  double optimum = 0.0;          // the quantity (C_T, C_P, eta) at the optimum
  double initial = 0.0;          // the same quantity of the initial design (metal blade)
  double space_min = 0.0, space_max = 0.0;  // the quantity's range over the design space (grid);
                                            // -inf, +inf when not assessed (no grid)
  double F_start = 0.0;          // CONMIN's objective at its start point (for DABFUN's default)
  double delfun = 0.0;           // DELFUN of the run; <= 0 means the legacy default 1e-4
  double dabfun = 0.0;           // DABFUN of the run; <= 0 means the legacy default 0.001 |F_start|
};

struct Significance {
  bool significant = true;
  double threshold = 0.0;        // max(DABFUN, DELFUN |initial|) in the quantity's units
  double variation = 0.0;        // space_max - space_min
  double improvement = 0.0;      // signed, positive = better than the initial design
  std::string reason;            // empty when significant; otherwise which test failed, with numbers
};

// CONMIN's absolute "no progress" threshold of a run, with the legacy defaults substituted as
// CONMIN substitutes them (DELFUN <= 0 -> 1e-4; DABFUN <= 0 -> 0.001 |F0|, then at least 1e-10).
double conmin_stopping_threshold(double delfun, double dabfun, double F_start, double F_reference);

Significance assess_significance(const SignificanceInput& in);

// The "significance" object of result.json / optimizations.json: threshold, improvement over the
// initial design, verdict and reason; the caller adds "variation_over_design_space".
nlohmann::json significance_json(const Significance& s, bool significant);

}  // namespace propopt
