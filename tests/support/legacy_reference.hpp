// Readers for the legacy CONMIN reference files (reference/conmin-legacy/<case>/): the call trace
// calls.csv (also the format of `propopt conmin`'s trace.csv) and gradients.csv, plus the
// relative comparison the legacy tests use.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace legacy {

// One request of the reverse-communication loop: `call,kind,x1..xn,obj,g1..gm,infog,iter`.
struct TraceRow {
  int call = 0;
  std::string kind;  // "obj" or "grad"
  std::vector<double> x;
  double obj = 0.0;
  std::vector<double> g;
  int infog = 0;
  int iter = 0;
};

struct Trace {
  std::size_t ndv = 0;
  std::size_t ncon = 0;
  std::vector<TraceRow> rows;
};

// Reads a calls.csv / trace.csv; NDV and NCON come from the header (x<i>, g<j> columns).
Trace read_trace(const std::filesystem::path& path);

// One row of gradients.csv: `call,iter,df1..dfn,nac,active_constraint_ids...` (nac "na" or empty
// when NFDG != 1).
struct GradientRow {
  int call = 0;
  int iter = 0;
  std::vector<double> df;
  int nac = -1;  // -1: not reported
  std::vector<int> active;
};
std::vector<GradientRow> read_gradients(const std::filesystem::path& path, std::size_t ndv);

// |a - b| <= tol * max(|a|, |b|), with exact equality accepted (also for 0 and 0).
bool close_relative(double a, double b, double tol);

// Cases under reference/conmin-legacy (folders holding a problem.json), sorted.
std::vector<std::string> legacy_case_names(const std::filesystem::path& root);

// Whole text file.
std::string read_text(const std::filesystem::path& path);

}  // namespace legacy
