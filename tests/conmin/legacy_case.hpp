// Reading a legacy CONMIN reference case (reference/conmin-legacy/<case>/): the parameters of
// result.json, the call trace calls.csv and the gradients gradients.csv, and replaying the trace
// through the reverse-communication solver.
#pragma once

#include <conmin/conmin.hpp>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "reference_problems.hpp"

namespace conmin_test {

struct LegacyCall {
  bool gradient = false;
  std::vector<double> x;
  double obj = 0;
  std::vector<double> g;
  bool finite_difference = false;
  int iter = 0;
};

struct LegacyCase {
  std::string name;
  conmin::ProblemSetup setup;
  conmin::Options options;
  std::vector<LegacyCall> calls;
  std::vector<std::vector<double>> gradients;  // DF at each grad row, in order
  std::vector<std::vector<int>> reported;      // NFDG = 1: constraint numbers reported (1-based)
  std::vector<double> final_x, final_g;
  double final_obj = 0;
  int iterations = 0;
  std::vector<std::string> termination;  // the legacy criterion lines of result.json
};

/// The directory of the committed reference cases.
std::string legacy_dir();
/// Loads a case; `r8` selects the promoted build (calls.r8.csv, constants = double).
LegacyCase load_legacy_case(const std::string& name, bool r8);

/// The reference problem `problem` with the legacy case's side constraints and linear flags
/// (VLB, VUB, ISC): the callback form of that legacy run.
ReferenceProblem reference_problem_of(const LegacyCase& lc, const std::string& problem);

/// Analytic constraint gradients for the NFDG = 1 cases (by problem name), row-major NCON x NDV.
std::vector<double> constraint_jacobian(const std::string& name, const std::vector<double>& x);

struct ReplayResult {
  std::size_t matched_calls = 0;  // calls whose kind and x agreed
  std::size_t legacy_calls = 0;
  std::size_t port_calls = 0;
  double worst_relative_x = 0;  // largest relative x difference among matched calls
  std::string first_mismatch;   // empty when the traces agree
  std::vector<double> x;        // final design of the port
  double obj = 0;
  std::vector<double> g;
  int iterations = 0;
  std::vector<std::string> termination;
};

/// Replays the legacy answers to the solver: at each request the solver's x must equal the legacy
/// x (relative tolerance `tol`); it is answered with the legacy values.
/// Analytic constraint gradients at x for NFDG = 1 (row-major NCON x NDV).
using JacobianFunction = std::function<std::vector<double>(const std::vector<double>&)>;

/// Reads calls.csv and gradients.csv (or their .r8 versions) of a case folder into lc.
void read_trace(LegacyCase& lc, const std::string& dir, bool r8);

ReplayResult replay(const LegacyCase& lc, double tol = 1e-10, std::ostream* report = nullptr,
                    int iprint = 0, const JacobianFunction& jacobian = {});

/// The text of a file of the case folder.
std::string read_case_file(const std::string& name, const std::string& file);

}  // namespace conmin_test
