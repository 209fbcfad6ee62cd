// The callback API on top of the reverse-communication Solver: minimize(problem, x0, settings).
#pragma once

#include <conmin/options.hpp>
#include <conmin/solver.hpp>
#include <conmin/verdict.hpp>
#include <functional>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

namespace conmin {

/// Objective and constraint values at x: set obj and g[0..NCON).
using ValueFunction =
    std::function<void(std::span<const double> x, double& obj, std::span<double> g)>;
/// Gradients at x: set df[0..NDV); for NFDG = 1 also the rows j in `wanted` of the NCON x NDV
/// row-major Jacobian dg (dg[j*NDV + i] = d g_j / d x_i). Other rows are ignored.
using GradientFunction = std::function<void(std::span<const double> x, std::span<double> df,
                                            std::span<double> dg, std::span<const int> wanted)>;

struct Problem {
  int ndv = 0;                ///< NDV
  int ncon = 0;               ///< NCON
  std::vector<double> lower;  ///< VLB, or empty (no side constraints)
  std::vector<double> upper;  ///< VUB, or empty
  std::vector<int> isc;       ///< ISC (size NCON or empty)
  ValueFunction values;       ///< required
  GradientFunction gradient;  ///< required when NFDG = 1 or 2
};

/// One request the solver made, as the legacy calls.csv records it.
struct CallRecord {
  bool gradient = false;           ///< kind: false = obj (INFO=1), true = grad (INFO=2)
  std::vector<double> x;           ///< the point handed over (unscaled)
  double obj = 0;                  ///< value returned (obj rows) or current OBJ (grad rows)
  std::vector<double> g;           ///< values returned (obj rows) or current G (grad rows)
  bool finite_difference = false;  ///< infog
  int iter = 0;                    ///< ITER at that moment
};

struct MinimizeSettings {
  Options options;                 ///< the CONMIN controls
  std::ostream* report = nullptr;  ///< legacy printed report (options.iprint 1..5)
  bool record_calls = false;       ///< fill Summary::calls
  bool record_history = true;      ///< fill Summary::history (Solver::keep_history)
  /// Parallel finite differences (NFDG = 0 or 2): number of threads evaluating the NDV perturbed
  /// points of one CNMN01 gradient at once (0 or 1 = serial). Requires `values` to be
  /// thread-safe (it is called concurrently with distinct x and output buffers). The recorded
  /// call sequence and every iterate are bit-identical to the serial run.
  int fd_threads = 0;
  /// Told at each SolverEvent (Solver::set_observer); read-only, never changes an iterate.
  std::function<void(const IterationState&)> observer;
  /// After the run, check the final point (check_final_point: Summary::verdict, success()). Off
  /// by default: the check calls `values` 1 + 2 NDV more times (outside the call sequence).
  bool check_final_point = false;
};

struct Summary {
  TerminationReason reason = TerminationReason::running;
  std::string reason_text;                        ///< to_string(reason)
  std::vector<std::string> termination_messages;  ///< the legacy criterion lines that hold
  std::vector<double> x;  ///< final X (last good design after analysis failure)
  double obj = 0;
  std::vector<double> g;
  std::vector<int> active;                  ///< active constraints (0-based)
  std::vector<int> violated;                ///< violated constraints (0-based)
  std::vector<int> active_side;             ///< active bounds: -(i+1) lower, +(i+1) upper of x_i
  int iterations = 0;                       ///< ITER
  int objective_calls = 0;                  ///< NCAL(1): evaluations incl. finite differences
  int finite_difference_calls = 0;          ///< evaluations with INFOG = 1
  int gradient_calls = 0;                   ///< NCAL(2): gradient stages
  int gradient_requests = 0;                ///< INFO = 2 requests made to the caller
  std::vector<IterationRecord> history;     ///< iteration 0 = start point (record_history)
  std::vector<Substitution> substitutions;  ///< legacy defaults substituted for given values
  Options effective_options;
  std::vector<CallRecord> calls;  ///< when settings.record_calls
  /// The first-order check of x (check_final_point); kind not_checked until it is made.
  Verdict verdict;
  /// The one rule for success (library, C API, `propopt conmin`, Python): the verdict is a KKT
  /// point within tolerance. CONMIN's own stop (reason) never says so by itself.
  bool success() const { return verdict.kind == VerdictKind::kkt_point; }
};

/// Runs CONMIN on the problem from x0. Throws std::invalid_argument for inconsistent input.
/// A non-finite OBJ or G returned by `values` (or a non-finite gradient) stops the run with
/// TerminationReason::analysis_failed and the last good design; an exception thrown by a callback
/// propagates.
Summary minimize(const Problem& problem, std::vector<double> x0, const MinimizeSettings& settings);

/// Fills summary from a finished solver: every field but calls, finite_difference_calls, gradient_requests.
void read_final_state(const Solver& solver, Summary& summary);

}  // namespace conmin
