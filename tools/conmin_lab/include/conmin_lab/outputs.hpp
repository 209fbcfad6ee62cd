// The files `propopt conmin` writes, in the layouts of the legacy reference runs
// (reference/conmin-legacy/<case>/): trace.csv like calls.csv, result.json like result.json.
// (report.txt is conmin's own legacy printer output, written as it comes.)
#pragma once

#include <conmin/conmin.hpp>

#include <nlohmann/json.hpp>

#include <string>

#include "conmin_lab/problem.hpp"

namespace propopt {

// A double in Fortran's ES25.17 edit (" 1.00000000000000000E+000"): 17 significant digits, which
// round-trips IEEE double, and the three-digit exponent of the reference files.
std::string fortran_es25_17(double value);

// `call,kind,x1..xn,obj,g1..gm,infog,iter`, one row per request CONMIN made, in order. For obj
// rows x is the point asked about and obj/g the values returned; for grad rows x is the current
// point and obj/g the current values; infog=1 marks finite-difference evaluations.
std::string trace_csv(const conmin::Summary& summary, std::size_t ndv, std::size_t ncon);

// What the run was given, for result.json.
struct ConminRunDescription {
  std::string problem_file;  // as given on the command line
  std::string constants;     // "legacy" or "double"
  int iprint = 0;
};

// Final x, obj, g, iterations, call counts, the termination reason and messages, the active
// sets, the effective options and substitutions, and the per-iteration history.
// `extra` (an object, e.g. the verdict's "verdict" and "kkt") is merged in at the end.
std::string result_json(const ConminProblem& problem, const conmin::Summary& summary,
                        const ConminRunDescription& run, const nlohmann::json& extra = nullptr);

}  // namespace propopt
