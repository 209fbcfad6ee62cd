// Loader of CONMIN problem files: JSON -> checked ConminProblem with compiled expressions.
#include "conmin_lab/problem.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "conmin_lab/problem_expression.hpp"
#include "propopt/base/errors.hpp"
#include "propopt/base/input_limits.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/common/number_text.hpp"
#include "propopt/common/output_text.hpp"
#include "propopt/formats/input_file.hpp"
#include "propopt/formats/json_block.hpp"

namespace propopt {

using nlohmann::json;

namespace {

// The legacy control parameters a problem file may set, and whether each must be an integer.
struct ConminOptionSpec {
  const char* name;
  bool integer;
  double min;  // allowed range (inclusive)
  double max;
};

constexpr double kAny = std::numeric_limits<double>::max();
constexpr double lo(const CountRange& r) { return r.lo; }
constexpr double hi(const CountRange& r) { return r.hi; }
using ranges::conmin_count, ranges::conmin_signed;

// Legacy names of the control parameters (CONMIN manual, COMMON /CNMN1/), 0 = legacy default; the
// integer ranges are those of input_ranges.hpp.
constexpr ConminOptionSpec kOptionSpecs[] = {
    {"IPRINT", true, lo(ranges::conmin_iprint), hi(ranges::conmin_iprint)},  // print level of report.txt (the command line's --iprint overrides it)
    {"NFDG", true, lo(ranges::conmin_nfdg), hi(ranges::conmin_nfdg)},  // 0 all gradients by finite differences, 1 all supplied, 2 objective supplied
    {"ITMAX", true, lo(conmin_count), hi(conmin_count)},  // iteration limit (0: 20)
    {"ICNDIR", true, lo(conmin_count), hi(conmin_count)},  // conjugate direction restart interval (0: NDV+1)
    {"NSCAL", true, lo(conmin_signed), hi(conmin_signed)},  // scaling: 0 none, >0 automatic every NSCAL iterations, <0 user SCAL
    {"LINOBJ", true, lo(conmin_signed), hi(conmin_signed)},  // non-zero: the objective is linear
    {"ITRM", true, lo(conmin_signed), hi(conmin_signed)},  // iterations of no progress before stopping (<=0: 3)
    {"N1", true, lo(conmin_count), hi(conmin_count)},  // legacy array dimension N1 (0: NDV+2; printed only)
    {"N2", true, lo(conmin_count), hi(conmin_count)},  // legacy array dimension N2 (0: NCON+2*NDV; printed only)
    {"N3", true, lo(conmin_count), hi(conmin_count)},  // legacy array dimension N3: the run stops when NAC >= N3 (0: NCON+2*NDV+1)
    {"N4", true, lo(conmin_count), hi(conmin_count)},  // legacy array dimension N4 (0: max(N3, NDV); printed only)
    {"N5", true, lo(conmin_count), hi(conmin_count)},  // legacy array dimension N5 (0: 2*N4; printed only)
    {"FDCH", false, -kAny, kAny},  // relative finite-difference step (0: 0.01)
    {"FDCHM", false, -kAny, kAny},  // minimum absolute finite-difference step (0: 0.01)
    {"CT", false, -kAny, kAny},  // constraint thickness, non-linear constraints (0: -0.1)
    {"CTMIN", false, -kAny, kAny},  // final constraint thickness, non-linear (0: 0.004)
    {"CTL", false, -kAny, kAny},  // constraint thickness, linear constraints (0: -0.01)
    {"CTLMIN", false, -kAny, kAny},  // final constraint thickness, linear (0: 0.001)
    {"THETA", false, -kAny, kAny},  // push-off factor (0: 1)
    {"PHI", false, -kAny, kAny},  // infeasibility penalty (internal in this CONMIN version: no effect)
    {"DELFUN", false, -kAny, kAny},  // relative objective convergence (0: 0.0001)
    {"DABFUN", false, -kAny, kAny},  // absolute objective convergence (0: 0.001 |OBJ0|)
    {"ALPHAX", false, -kAny, kAny},  // maximum fractional change of a variable in a line search (0: 0.1)
    {"ABOBJ1", false, -kAny, kAny},  // expected fractional objective change of the first step (0: 0.1)
};

[[noreturn]] void bad(const std::string& where, const std::string& what) {
  throw InputError(where + ": " + what);
}

// The problem file's numbers are quoted exactly (17 digits), not as the 6-digit number_text of
// the case files' messages.
using propopt_common::round_trip_number;

std::string nonfinite_text(double v) { return std::isnan(v) ? "NaN" : (v > 0 ? "+Inf" : "-Inf"); }

// An expression: a non-empty string (a muparser expression).
std::string expression_text(const JsonBlock& b, const std::string& key) {
  if (!b.is_text(key)) bad(b.path(key), b.has(key) ? "must be a string (a muparser expression)" : "missing");
  const auto text = b.text(key);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) bad(b.path(key), "is empty");
  return text;
}

// `negated`: the expression enters as -(text) ("maximize", the second half of an equality).
std::size_t compile_text(ExpressionSet& set, const std::string& text, const std::string& where, bool negated) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) bad(where, "is empty");
  try {
    return set.add(negated ? "-(" + text + ")" : text, where);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

std::size_t compile(ExpressionSet& set, const JsonBlock& b, const std::string& key, bool negated = false) {
  return compile_text(set, expression_text(b, key), b.path(key), negated);
}

// Gradient list: exactly one expression per design variable.
std::vector<std::size_t> compile_gradient(ExpressionSet& set, const JsonBlock& b, std::size_t ndv, bool negated = false) {
  const std::string where = b.path("gradient");
  const auto list = b.text_list("gradient");
  if (list.size() != ndv)
    bad(where, "has " + std::to_string(list.size()) + " entries, expected " + std::to_string(ndv) +
                   " (one derivative per design variable)");
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < ndv; ++i)
    indices.push_back(compile_text(set, list[i], where + "[" + std::to_string(i) + "]", negated));
  return indices;
}

}  // namespace

struct ConminProblem::Compiled {
  explicit Compiled(std::vector<std::string> names) : set(std::move(names)) {}
  ExpressionSet set;
  std::size_t objective = 0;
  std::vector<std::size_t> objective_gradient;                // empty: not supplied
  std::vector<std::size_t> constraints;
  std::vector<std::vector<std::size_t>> constraint_gradients;  // empty entries: not supplied
  std::mutex mutex;
};

ConminProblem::ConminProblem() = default;
ConminProblem::~ConminProblem() = default;
ConminProblem::ConminProblem(ConminProblem&&) noexcept = default;
ConminProblem& ConminProblem::operator=(ConminProblem&&) noexcept = default;

double ConminProblem::option(const std::string& legacy_name, double fallback) const {
  const auto it = options.find(legacy_name);
  return it == options.end() ? fallback : it->second;
}

double ConminProblem::objective(std::span<const double> x) const {
  std::scoped_lock lock(compiled->mutex);
  compiled->set.set_point(x);
  return compiled->set.evaluate(compiled->objective);
}

std::vector<double> ConminProblem::constraints(std::span<const double> x) const {
  std::scoped_lock lock(compiled->mutex);
  compiled->set.set_point(x);
  std::vector<double> g;
  for (const auto index : compiled->constraints) g.push_back(compiled->set.evaluate(index));
  return g;
}

ConminEvaluation ConminProblem::evaluate(std::span<const double> x) const {
  std::scoped_lock lock(compiled->mutex);
  compiled->set.set_point(x);
  ConminEvaluation e;
  e.obj = compiled->set.evaluate(compiled->objective);
  for (const auto index : compiled->constraints) e.g.push_back(compiled->set.evaluate(index));
  return e;
}

bool ConminProblem::has_objective_gradient() const { return !compiled->objective_gradient.empty(); }
bool ConminProblem::has_constraint_gradient(std::size_t j) const {
  return !compiled->constraint_gradients.at(j).empty();
}
bool ConminProblem::has_all_constraint_gradients() const {
  for (std::size_t j = 0; j < ncon(); ++j)
    if (!has_constraint_gradient(j)) return false;
  return true;
}

bool ConminProblem::has_any_gradient() const {
  if (has_objective_gradient()) return true;
  for (std::size_t j = 0; j < ncon(); ++j)
    if (has_constraint_gradient(j)) return true;
  return false;
}

namespace {
std::vector<double> evaluate_list(ExpressionSet& set, const std::vector<std::size_t>& indices,
                                  std::span<const double> x, const char* what) {
  if (indices.empty()) throw std::logic_error(std::string(what) + " is not supplied by the problem file");
  set.set_point(x);
  std::vector<double> values;
  for (const auto index : indices) values.push_back(set.evaluate(index));
  return values;
}
}  // namespace

std::vector<double> ConminProblem::objective_gradient(std::span<const double> x) const {
  std::scoped_lock lock(compiled->mutex);
  return evaluate_list(compiled->set, compiled->objective_gradient, x, "objective.gradient");
}

std::vector<double> ConminProblem::constraint_gradient(std::size_t j, std::span<const double> x) const {
  std::scoped_lock lock(compiled->mutex);
  return evaluate_list(compiled->set, compiled->constraint_gradients.at(j), x, "constraints[].gradient");
}

std::vector<double> ConminProblem::initial_in_bounds() const {
  auto x = initial;
  if (!has_side_constraints) return x;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] < lower[i])
      x[i] = lower[i];
    else if (x[i] > upper[i])
      x[i] = upper[i];
  }
  return x;
}

namespace {

void read_variables(const JsonBlock& root, ConminProblem& p, const LoaderSettings& settings) {
  if (!root.has("variables")) bad("variables", "missing (a list of design variables, NDV >= 1)");
  const auto list = root.block_list("variables");
  if (list.empty()) bad("variables", "is empty: NDV = 0, at least one design variable is required (NDV >= 1)");
  for (const auto& v : list) p.has_side_constraints |= v.has("lower") || v.has("upper");
  for (const auto& v : list) {
    v.reject_unknown({"name", "initial", "lower", "upper", "scale", "unit"});
    if (!v.is_text("name")) bad(v.path("name"), "missing (a string)");
    if (!v.has("initial")) bad(v.path("initial"), "missing (the starting value)");
    const auto name = v.text("name");
    if (name.size() > limits::kMaxVariableNameBytes)
      bad(v.path("name"), "is " + std::to_string(name.size()) + " characters long, more than the limit of " +
                              std::to_string(limits::kMaxVariableNameBytes));
    const std::string field = v.where() + " (" + name + ")";
    const JsonBlock named = v.renamed(field);  // messages name the variable: "variables[0] (x1).lower"
    p.variable_names.push_back(name);
    p.variable_units.push_back(v.text_or("unit", ""));
    p.initial.push_back(named.number("initial"));
    p.lower.push_back(named.number_or("lower", -settings.missing_bound));
    p.upper.push_back(named.number_or("upper", settings.missing_bound));
    if (p.lower.back() > p.upper.back())
      bad(field, "lower " + round_trip_number(p.lower.back()) + " > upper " + round_trip_number(p.upper.back()) +
                     " (a bound pair must satisfy lower <= upper)");
    p.scale.push_back(named.number_or("scale", settings.default_scale));
    if (!(p.scale.back() > 0.0)) bad(named.path("scale"), "must be > 0 (SCAL, used when NSCAL < 0)");
  }
}

void read_options(const JsonBlock& root, ConminProblem& p) {
  if (!root.has("options")) return;
  const JsonBlock options = root.block("options");
  const std::span<const ConminOptionSpec> specs = kOptionSpecs;
  for (const auto& key : options.keys()) {
    const std::string where = options.path(key);
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](const auto& s) { return key == s.name; });
    if (spec == specs.end()) {
      std::string list;
      for (const auto& s : specs) list += std::string(list.empty() ? "" : ", ") + s.name;
      if (key == "NDV" || key == "NCON" || key == "NSIDE")
        bad(where, "is not an option: it follows from the variables, constraints and bounds");
      bad(where, "unknown option name (allowed: " + list + ")");
    }
    const double v = options.number(key);
    if (spec->integer && std::trunc(v) != v) bad(where, "must be an integer");
    if (v < spec->min || v > spec->max)
      bad(where, round_trip_number(v) + " is outside the allowed range [" + round_trip_number(spec->min) + ", " +
                     round_trip_number(spec->max) + "]");
    p.options[key] = v;
  }
}

void read_functions(const JsonBlock& root, ConminProblem& p) {
  auto& c = *p.compiled;
  if (!root.has("objective")) bad("objective", "missing (an object with \"expression\")");
  const JsonBlock objective = root.block("objective");
  objective.reject_unknown({"expression", "gradient", "maximize"});
  // CONMIN minimizes: a maximized f is handed over as OBJ = -f (and its gradient negated).
  p.maximize = objective.boolean_or("maximize", false);
  c.objective = compile(c.set, objective, "expression", p.maximize);
  if (objective.has("gradient")) c.objective_gradient = compile_gradient(c.set, objective, p.ndv(), p.maximize);

  if (!root.has("constraints")) return;
  for (const auto& g : root.block_list("constraints")) {
    g.reject_unknown({"name", "expression", "gradient", "linear", "equality"});
    const bool linear = g.boolean_or("linear", false);
    // CONMIN knows only g <= 0: an equality h = 0 becomes the pair h <= 0 and -h <= 0.
    const bool equality = g.boolean_or("equality", false);
    const std::string name = g.text_or("name", "");
    for (const bool negated : equality ? std::vector<bool>{false, true} : std::vector<bool>{false}) {
      p.constraint_names.push_back(name.empty() || !equality ? name : name + (negated ? " (h >= 0)" : " (h <= 0)"));
      c.constraints.push_back(compile(c.set, g, "expression", negated));
      c.constraint_gradients.push_back(g.has("gradient") ? compile_gradient(c.set, g, p.ndv(), negated)
                                                         : std::vector<std::size_t>{});
      p.isc.push_back(linear ? 1 : 0);
    }
  }
}

// "known_optimum": {"x": [...], "f": ...}: a teaching marker only (the run never reads it).
void read_known_optimum(const JsonBlock& root, ConminProblem& p) {
  if (!root.has("known_optimum")) return;
  const JsonBlock known = root.block("known_optimum");
  known.reject_unknown({"x", "f"});
  p.known_optimum = known.number_list("x");
  if (p.known_optimum.size() != p.ndv())
    bad(known.path("x"), "has " + std::to_string(p.known_optimum.size()) + " entries, expected NDV = " +
                             std::to_string(p.ndv()) + " (one per variable)");
  for (const double v : p.known_optimum)
    if (!std::isfinite(v)) bad(known.path("x"), "must hold finite numbers");
  if (known.has("f")) p.known_optimum_f = known.number("f");
}

// Refuses, before anything is compiled or allocated, a problem whose work arrays exceed the budget.
void check_work_memory(const JsonBlock& top, const ConminProblem& p, const LoaderSettings& settings) {
  double ncon = 0;
  if (top.has("constraints"))
    for (const auto& g : top.block_list("constraints")) ncon += g.boolean_or("equality", false) ? 2 : 1;
  const double ndv = static_cast<double>(p.ndv());
  const limits::ConminDimensions given{p.option("N1", 0), p.option("N2", 0), p.option("N3", 0), p.option("N4", 0),
                                       p.option("N5", 0)};
  limits::check_work_bytes(limits::conmin_work_bytes(ndv, ncon, given),
                           "CONMIN's work arrays for NDV = " + round_trip_number(ndv) + ", NCON = " + round_trip_number(ncon) +
                               " and N1..N5 (options.N1..N5, 0 = the default)",
                           settings.allow_large);
  // The records grow with every iteration until the outputs are written: ITMAX bounds them.
  const double itmax = p.option("ITMAX", 0) > 0 ? p.option("ITMAX", 0) : 20;  // 0: CONMIN's 20
  limits::check_work_bytes(limits::conmin_record_bytes(ndv, ncon, itmax),
                           "options.ITMAX = " + round_trip_number(itmax) +
                               " iterations: the trace, history and report CONMIN's run records",
                           settings.allow_large, 0, "lower options.ITMAX, or --allow-large runs it anyway");
}

// NFDG=1: CONMIN asks for every gradient; NFDG=2: only the objective's.
void check_gradients_for_nfdg(const ConminProblem& p) {
  const int nfdg = p.nfdg();
  if (nfdg >= 1 && !p.has_objective_gradient())
    bad("objective.gradient", "missing: NFDG=" + std::to_string(nfdg) + " needs the objective gradient (or use NFDG=0)");
  if (nfdg != 1) return;
  for (std::size_t j = 0; j < p.ncon(); ++j)
    if (!p.has_constraint_gradient(j))
      bad("constraints[" + std::to_string(j) + "].gradient",
          "missing: NFDG=1 needs every constraint gradient (or use NFDG=2 for finite-difference constraint gradients)");
}

// A function that is NaN or Inf at the start cannot be optimized: bad input, reported by field.
void check_initial_point(const ConminProblem& p) {
  const auto x = p.initial_in_bounds();
  auto& c = *p.compiled;
  c.set.set_point(x);
  for (std::size_t k = 0; k < c.set.size(); ++k) {
    const double v = c.set.evaluate(k);
    if (!std::isfinite(v))
      bad(c.set.field(k), "\"" + c.set.text(k) + "\" is " + nonfinite_text(v) +
                              " at the initial point (every function must be finite there)");
  }
}

}  // namespace

ConminProblem parse_conmin_problem(const std::string& json_text, const std::string& origin,
                                   const LoaderSettings& settings) {
  const json root = parse_strict_json(json_text, origin);
  if (!root.is_object()) throw InputError(origin + ": the problem file must hold a JSON object");
  try {
    const JsonBlock top(root, "");
    top.reject_unknown({"name", "description", "variables", "objective", "constraints", "options", "known_optimum"});
    ConminProblem p;
    p.name = top.text_or("name", std::filesystem::path(origin).stem().string());
    read_variables(top, p, settings);
    read_options(top, p);
    read_known_optimum(top, p);
    check_work_memory(top, p, settings);
    try {
      p.compiled = std::make_unique<ConminProblem::Compiled>(p.variable_names);
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
    read_functions(top, p);
    check_gradients_for_nfdg(p);
    check_initial_point(p);
    return p;
  } catch (const json::exception& e) {
    throw InputError(origin + ": " + e.what());
  } catch (const InputError& e) {
    throw InputError(origin + ": " + e.what());
  }
}

ConminProblem load_conmin_problem(const std::filesystem::path& path, const LoaderSettings& settings) {
  auto p = parse_conmin_problem(read_input_file(path, "problem file"), path.string(), settings);
  p.source = path;
  return p;
}

}  // namespace propopt
