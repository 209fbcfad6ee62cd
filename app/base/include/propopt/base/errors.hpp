// Error kinds of the command-line tool and their exit codes. Every failure a user can cause or
// meet (input, resources, output, signals) is one of these types, caught in one place (main.cpp).
//   0    success
//   1    internal error (a bug: please report); also `conmin-diff`: the two files differ
//   2    bad input: command line, case or problem file, or a size beyond the limits
//        (the message names the field and its allowed range)
//   3    analysis failed: NaN, singular stiffness, non-converging or diverging aeroelastic loop
//   4    output failed: --out cannot be written (read-only, a file, full disk, file-size limit)
//        or is in use by another run; nothing new is left in it
//   5    out of memory while running (a size the limits let through with --allow-large)
//   128+N  interrupted by signal N (130 SIGINT, 143 SIGTERM, 129 SIGHUP); nothing new is left
#pragma once

#include <stdexcept>
#include <string>

namespace propopt {

enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,
  kExitInput = 2,
  kExitAnalysis = 3,
  kExitOutput = 4,
  kExitOutOfMemory = 5,
  kExitSignalBase = 128,  // + the signal number
};

// Bad input: a missing or malformed file, an unknown key, a value out of its allowed range, a
// size beyond the limits.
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

// The results could not be written (the message names the path and the reason).
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A signal (SIGINT, SIGTERM, SIGHUP) stopped the run; the outputs were rolled back.
struct Interrupted : std::runtime_error {
  explicit Interrupted(int signal_number)
      : std::runtime_error("interrupted by signal " + std::to_string(signal_number)),
        signal(signal_number) {}
  int signal;
};

}  // namespace propopt
