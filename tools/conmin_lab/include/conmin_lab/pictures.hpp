// `propopt conmin --plot`: the pictures of a run (gnuplot, via plot.hpp).
//   convergence.png  the objective (a log axis when f > 0 spans more than two decades, the file's
//                    known optimum as a line) and the largest constraint violation against
//                    iteration (a log axis when CTMIN would vanish on a linear one);
//   path.png         (two variables only) labelled contours of the objective, each constraint's
//                    g = 0 line with its infeasible side shaded (overlaps in a grey of their own),
//                    named as in the file, the bounds, the iterates, every line-search trial
//                    point and the file's known optimum; equal scales when both variables share
//                    a unit (and their ranges are within a factor 5).
// The functions are sampled on a grid over the region the run visited (the extra evaluations
// are not part of CONMIN's run and are not in trace.csv). Without gnuplot a warning is printed
// and the data and scripts stay beside the missing images.
#pragma once

#include <filesystem>
#include <vector>

#include "conmin_lab/history.hpp"
#include "conmin_lab/problem.hpp"

namespace propopt {

// `ctmin` (CONMIN's |CTMIN|) and `feasibility` (the verdict's tolerance, the run's own CTMIN, so
// that the two are one line) are drawn as reference lines under the largest violation.
void draw_conmin_pictures(const ConminProblem& problem, const std::vector<IterationView>& views,
                          const std::filesystem::path& dir, double ctmin, double feasibility);

}  // namespace propopt
