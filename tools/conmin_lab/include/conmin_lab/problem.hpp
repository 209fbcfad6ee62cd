// A CONMIN problem given as a JSON file of expressions (the format of the problem.json files in
// reference/conmin-legacy/<case>/):
//
//   { "name": "...",                                  (optional)
//     "variables":   [ {"name": "x1", "initial": 1, "lower": 0, "upper": 42, "scale": 1,
//                       "unit": "cm"}, ... ],             (unit optional: pictures only)
//     "objective":   {"expression": "...", "gradient": ["d/dx1", ...],    (gradient optional)
//                     "maximize": false},                               (optional)
//     "constraints": [ {"expression": "...", "gradient": [...], "linear": true,
//                       "equality": false}, ... ],  (optional)
//     "options":     {"NFDG": 1, "ITMAX": 100, ...},  (legacy names; 0 means the legacy default)
//     "known_optimum": {"x": [1, -1], "f": 4} }     (optional, f optional: marked in path.png)
//
// A constraint's "name" ("stress in bar 1") is said beside its number in the verdict, explain.md
// and the pictures' keys: "g1 (stress in bar 1)".
// A constraint is satisfied when its expression is <= 0. Any bound on any variable means NSIDE=1;
// a missing bound is then +-LoaderSettings::missing_bound. `scale` is SCAL, used when NSCAL < 0.
// `linear: true` is ISC=1.
// `"maximize": true` in the objective hands CONMIN OBJ = -f (trace.csv and result.json then hold
// -f). `"equality": true` turns h = 0 into two constraints h <= 0 and -h <= 0, in that order
// (NCON counts both); CONMIN then works inside the band |h| <= CTMIN that its thickness allows. Expressions are muparser syntax with Fortran arithmetic (see
// conmin_problem_expression.hpp): + - * / ^, parentheses, pi, sqrt sin cos tan exp log (natural)
// abs and muparser's other functions.
//
// Every defect is reported as propopt::InputError naming the field and its allowed range, before
// anything runs: malformed JSON, unknown keys or option names, NDV = 0, lower > upper, an
// expression that does not parse or names an unknown variable, a gradient list of the wrong
// length, gradients missing where NFDG needs them, NaN or Inf at the initial point.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace propopt {

class ExpressionSet;

struct LoaderSettings {
  // Magnitude of the bound put in place of a missing lower/upper bound when another variable is
  // bounded (CONMIN's NSIDE=1 needs both arrays). Large but finite: CONMIN does arithmetic on it.
  double missing_bound = 1.0e20;
  // SCAL of a variable without "scale" (only used when NSCAL < 0).
  double default_scale = 1.0;
  // Run a problem whose CONMIN work arrays exceed limits::kMaxWorkBytes (`--allow-large`).
  bool allow_large = false;
};

// Values and gradients at one point; gradients only when the file supplies them.
struct ConminEvaluation {
  double obj = 0.0;
  std::vector<double> g;  // one per constraint, feasible when <= 0
};

class ConminProblem {
 public:
  ConminProblem();
  ~ConminProblem();
  ConminProblem(ConminProblem&&) noexcept;
  ConminProblem& operator=(ConminProblem&&) noexcept;

  std::string name;                         // "name" of the file, or the file's stem
  std::filesystem::path source;             // the file it came from
  std::vector<std::string> variable_names;  // NDV entries
  std::vector<std::string> variable_units;  // NDV entries, "unit" of each variable ("" when not given)
  std::vector<double> initial;              // X on the first call
  std::vector<double> lower, upper;         // VLB, VUB (meaningful when has_side_constraints)
  std::vector<double> scale;                // SCAL (used when NSCAL < 0)
  bool has_side_constraints = false;        // NSIDE = 1
  std::vector<int> isc;                     // ISC, one per constraint: 1 linear, 0 not
  std::vector<std::string> constraint_names;  // one per constraint, "" when the file names none
  std::vector<double> known_optimum;        // "known_optimum.x" (NDV entries), or empty
  std::optional<double> known_optimum_f;    // "known_optimum.f", when given
  std::map<std::string, double> options;    // as given in the file (legacy names)
  bool maximize = false;                    // "maximize": true: CONMIN's OBJ is -f

  std::size_t ndv() const { return variable_names.size(); }
  std::size_t ncon() const { return isc.size(); }
  // Value of an option from the file, or `fallback` (the legacy "use the default" value 0).
  double option(const std::string& legacy_name, double fallback = 0.0) const;
  int nfdg() const { return static_cast<int>(option("NFDG")); }

  // The callables. Thread-safe (evaluations are serialized). Results may be NaN/Inf: the caller
  // decides what that means (the loader already rejected NaN/Inf at the initial point).
  double objective(std::span<const double> x) const;
  std::vector<double> constraints(std::span<const double> x) const;
  ConminEvaluation evaluate(std::span<const double> x) const;  // objective and constraints
  bool has_objective_gradient() const;
  bool has_constraint_gradient(std::size_t j) const;
  bool has_all_constraint_gradients() const;
  bool has_any_gradient() const;  // the objective's or any constraint's
  std::vector<double> objective_gradient(std::span<const double> x) const;
  std::vector<double> constraint_gradient(std::size_t j, std::span<const double> x) const;

  // The initial point moved into the bounds exactly as CONMIN does on entry (x < VLB -> VLB,
  // x > VUB -> VUB), where the loader checks the functions for NaN/Inf.
  std::vector<double> initial_in_bounds() const;

  // Internal: filled by the loader.
  struct Compiled;
  std::unique_ptr<Compiled> compiled;
};

// Loads and checks a problem file; throws propopt::InputError naming the field on any defect.
ConminProblem load_conmin_problem(const std::filesystem::path& path, const LoaderSettings& settings = {});
// Same, from JSON text (`origin` names it in messages; used by the tests).
ConminProblem parse_conmin_problem(const std::string& json_text, const std::string& origin,
                                   const LoaderSettings& settings = {});

}  // namespace propopt
