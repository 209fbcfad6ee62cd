// Error kinds of the command-line tool and their exit codes.
//   0  success
//   1  internal error (a bug: please report)
//   2  bad input: command line, case or problem file (the message names the field and the range)
//   3  analysis failed: NaN, singular stiffness, non-converging or diverging aeroelastic loop
// `propopt conmin-diff` also exits with 1 when the two files differ (InputsDiffer, no message).
#pragma once

#include <stdexcept>
#include <string>

namespace propopt {

enum ExitCode : int { kExitOk = 0, kExitInternal = 1, kExitInput = 2, kExitAnalysis = 3 };

// Bad input: a missing or malformed file, an unknown key, a value out of its allowed range.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Not an error but a result: `propopt conmin-diff` found the inputs different (its report is
// already printed); main() exits with 1 and prints nothing more.
struct InputsDiffer {};

// Numerical trouble detected in an analysis (never silently turned into numbers).
struct AnalysisError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace propopt
