// The flat-objective rule: is an optimum of our model significant? CONMIN stops when the objective
// changes, for ITRM iterations in a row, by less than DELFUN relative to |F| or less than DABFUN
// absolute (legacy default 0.001 |F0|, F0 = the objective at the start; reference/ASSUMPTIONS.md
// "CONMIN's controls"). A change below max(DABFUN, DELFUN |F|) is therefore below the resolution of
// the run. Two different answers, two labels:
//   "flat": the objective near the optimum varies by less than that threshold, measured on the
//       landscape (the grid over the whole design space): at least `flat_fraction` of its converged
//       points lie within the threshold of the best value (without a grid: the whole variation,
//       max - min, is below the threshold);
//   "no better than the metal blade": the optimum's improvement over the initial design (the
//       paper's "initial": the metal blade; signed, an "optimum" worse than it improves by a
//       negative amount) is below the threshold: the objective need not be flat at all.
// A row with either label is left out of every tally of signs or hits (and says which label).
#pragma once

#include <string>
#include <vector>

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

// The landscape of the run's quantity, for the "flat" label (empty: no grid, the variation test only).
struct GridSample {
  std::vector<double> values;   // the quantity at the landscape's converged points
  std::size_t failed = 0;       // the landscape's points whose analysis failed (not in values)
  double flat_fraction = 0.25;  // "flat" when at least this fraction is within the threshold of the best
};

struct Significance {
  bool significant = true;
  double threshold = 0.0;        // max(DABFUN, DELFUN |initial|) in the quantity's units
  double variation = 0.0;        // space_max - space_min
  double improvement = 0.0;      // signed, positive = better than the initial design
  bool flat = false;             // label "flat"
  bool no_better_than_metal = false;  // label "no better than the metal blade"
  std::size_t grid_points = 0;   // the landscape's converged points assessed (0: no grid)
  std::size_t within_threshold = 0;  // of those, within the threshold of the best
  std::size_t grid_failed = 0;   // the landscape's failed points (left out of grid_points)
  std::string reason;            // empty when significant; otherwise which test failed, with numbers
  // "significant", "flat", "no better than the metal blade" or "flat; no better than the metal blade".
  std::string label() const;
  double fraction_within() const { return grid_points ? double(within_threshold) / double(grid_points) : 0.0; }
};

// CONMIN's absolute "no progress" threshold of a run, with the legacy defaults substituted as
// CONMIN substitutes them (DELFUN <= 0 -> 1e-4; DABFUN <= 0 -> 0.001 |F0|, then at least 1e-10).
double conmin_stopping_threshold(double delfun, double dabfun, double F_start, double F_reference);

Significance assess_significance(const SignificanceInput& in, const GridSample& grid = {});

// The "significance" object of result.json / optimizations.json: threshold, improvement over the
// initial design, verdict, label, the grid's fraction within the threshold of the best (with its
// failed points) and reason; the caller adds "variation_over_design_space".
nlohmann::json significance_json(const Significance& s, bool significant);

}  // namespace propopt
