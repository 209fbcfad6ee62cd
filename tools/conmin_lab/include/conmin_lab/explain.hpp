// `propopt conmin --explain`: a narrated account of a run in plain words, from the solver's own
// state at each iteration (conmin_history.hpp): the active and violated constraints and by how
// much, the push-off factors, how the direction was found (steepest descent, Fletcher-Reeves
// conjugate and why it restarted, Zoutendijk's feasible direction and its sub-problem's answer),
// every line-search trial point and what became of it, the step, the change of the objective,
// why the run stopped and the verdict. Markdown (explain.md), also printed to the terminal.
#pragma once

#include <conmin/conmin.hpp>

#include <string>
#include <vector>

#include "conmin_lab/history.hpp"
#include "conmin_lab/problem.hpp"
#include "conmin_lab/verdict.hpp"

namespace propopt {

std::string explain_run(const ConminProblem& problem, const conmin::Summary& summary,
                        const std::vector<IterationView>& views, const ConminVerdict& verdict);

}  // namespace propopt
