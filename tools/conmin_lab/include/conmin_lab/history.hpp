// The per-iteration record of a `propopt conmin` run, assembled from the solver's observer
// snapshots (conmin::IterationState) and the call trace: where each iteration started, the
// gradients, the active set, the direction and how it was found, every line-search trial point,
// the step and where it ended. It feeds history.json, --explain and the pictures.
#pragma once

#include <conmin/conmin.hpp>

#include <optional>
#include <string>
#include <vector>

#include "conmin_lab/problem.hpp"

namespace propopt {

struct LineSearchTrial {
  std::vector<double> x;
  double alpha = 0;  // the step along the direction: x = x_start + alpha * direction
  double f = 0;
  std::vector<double> g;
  bool accepted = false;  // the iteration ended at this point
};

struct IterationView {
  int iter = 0;
  std::vector<double> x_start, g_start;  // where the iteration started
  double f_start = 0;
  std::optional<conmin::IterationState> gradients, direction;  // the observer's snapshots
  std::vector<LineSearchTrial> trials;
  std::vector<double> x, g;  // where it ended (iteration 0: the start point)
  double f = 0;
  double alpha = 0;  // ALP taken (0: no move)
  int active = 0, violated = 0;
};

// One entry per IterationRecord of the summary (iteration 0 = the start point).
std::vector<IterationView> iteration_views(const conmin::Summary& summary,
                                           const std::vector<conmin::IterationState>& events);

// Largest violation max(0, g_j) of a constraint vector (bounds are enforced by CONMIN).
double largest_violation(const std::vector<double>& g);

// history.json: per iteration x, f, g, gradients, active set, direction, trial points, alpha.
std::string history_json(const ConminProblem& problem, const std::vector<IterationView>& views);

// Names of an active-set entry (IC value, 1-based; > NCON is a bound from `side`).
std::string active_row_name(const ConminProblem& problem, int ic_entry, const conmin::IterationState& state);

}  // namespace propopt
