// Runs CONMIN (conmin::minimize) on a problem file: the file's options by legacy name, its SCAL,
// bounds and ISC, its expressions as the analysis; the call trace and the legacy report recorded.
#pragma once

#include <conmin/conmin.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "conmin_lab/problem.hpp"

namespace propopt {

struct ConminRunSettings {
  conmin::Constants constants = conmin::Constants::single_literals;  // --constants legacy|double
  std::optional<int> iprint;  // --iprint; unset: the file's IPRINT, else kDefaultIprint
  // Called at every request and solver event with CONMIN's iteration (ITER), its limit (ITMAX, 20
  // when the file leaves it at 0) and the requests so far (a progress display); empty: none.
  std::function<void(int iteration, int itmax, long requests)> progress;
};

// IPRINT of report.txt when neither the command line nor the file sets it: initial and final
// information plus one block per iteration, enough to follow a teaching example.
inline constexpr int kDefaultIprint = 2;

struct ConminRun {
  conmin::Summary summary;  // with the call trace (summary.calls)
  std::string report;       // the legacy printout at `iprint`
  int iprint = 0;
  std::vector<conmin::IterationState> events;  // the solver's observer snapshots, in order
};

// conmin::Options from the file (legacy names) and the run settings. Throws InputError naming the
// option when conmin rejects a value.
conmin::Options conmin_options(const ConminProblem& problem, const ConminRunSettings& settings);

// Runs to the end. std::invalid_argument from conmin becomes InputError; a non-finite value during
// the run ends it with TerminationReason::analysis_failed (the caller decides the exit code).
ConminRun run_conmin_problem(const ConminProblem& problem, const ConminRunSettings& settings);

}  // namespace propopt
