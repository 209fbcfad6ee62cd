#include "conmin_lab/verdict.hpp"
#include "propopt/common/number_text.hpp"
#include "propopt/common/output_text.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace propopt {

using nlohmann::json;

namespace {

using propopt_common::formatted;
constexpr auto kVerdictDigits = propopt_common::significant(4);  // every number of the verdict's text

conmin::PointFunction values_of(const VerdictFunctions& functions) {
  return [&functions](std::span<const double> x, double& f, std::span<double> g) {
    const auto e = functions.evaluate(x);
    f = e.obj;
    std::copy(e.g.begin(), e.g.end(), g.begin());
  };
}

std::string function_name(int function) { return function < 0 ? "f" : "g" + std::to_string(function + 1); }

std::string mismatch_text(const std::vector<std::string>& names, const std::vector<std::string>& constraint_names,
                          const conmin::GradientMismatch& m) {
  // "dg1/dx2 (stress in bar 1)": the constraint's name, when the file gives one, after the derivative.
  const std::string label = m.function < 0 ? "" : conmin::constraint_label(m.function, constraint_names);
  const std::string named = label.substr(std::min(label.size(), function_name(m.function).size()));
  return "d" + function_name(m.function) + "/d" + names[static_cast<std::size_t>(m.variable)] + named +
         ": supplied " + formatted(m.supplied, kVerdictDigits) + ", central difference " + formatted(m.central, kVerdictDigits);
}

const char* kind_name(conmin::VerdictKind k) {
  switch (k) {
    case conmin::VerdictKind::kkt_point: return "kkt_point";
    case conmin::VerdictKind::not_optimal: return "not_optimal";
    case conmin::VerdictKind::infeasible: return "infeasible";
    case conmin::VerdictKind::not_checked: return "not_checked";
  }
  return "";
}

std::string multiplier_label(const std::vector<std::string>& names, const std::vector<std::string>& constraint_names,
                             const conmin::Multiplier& m) {
  const auto name = [&] { return names[static_cast<std::size_t>(m.index)]; };
  switch (m.kind) {
    case conmin::Multiplier::Kind::constraint: return conmin::constraint_label(m.index, constraint_names);
    case conmin::Multiplier::Kind::lower_bound: return name() + " >= lower";
    case conmin::Multiplier::Kind::upper_bound: return name() + " <= upper";
  }
  return "";
}

}  // namespace

VerdictFunctions verdict_functions(const ConminProblem& problem) {
  VerdictFunctions f;
  f.variable_names = problem.variable_names;
  f.constraint_names = problem.constraint_names;
  f.ncon = problem.ncon();
  for (const int isc : problem.isc) f.linear.push_back(isc > 0);
  if (problem.has_side_constraints) f.lower = problem.lower, f.upper = problem.upper;
  f.evaluate = [&problem](std::span<const double> x) { return problem.evaluate(x); };
  f.objective_gradient = problem.has_objective_gradient();
  for (std::size_t j = 0; j < problem.ncon(); ++j) f.constraint_gradient.push_back(problem.has_constraint_gradient(j));
  f.supplied = [&problem](std::span<const double> x) {
    SuppliedGradients s;
    if (problem.has_objective_gradient()) s.df = problem.objective_gradient(x);
    s.dg.resize(problem.ncon());
    for (std::size_t j = 0; j < problem.ncon(); ++j)
      if (problem.has_constraint_gradient(j)) s.dg[j] = problem.constraint_gradient(j, x);
    return s;
  };
  return f;
}

conmin::PointDerivatives derivatives_at(const VerdictFunctions& functions, const std::vector<double>& x,
                                        conmin::PointDerivatives* central) {
  conmin::PointDerivatives d;
  d.x = x;
  const auto e = functions.evaluate(x);
  d.f = e.obj;
  d.g = e.g;
  d.lower = functions.lower, d.upper = functions.upper;
  d.linear = functions.linear;
  conmin::PointDerivatives c = d;
  conmin::central_difference_gradients(values_of(functions), x, static_cast<int>(functions.ncon), c.df, c.dg);
  const SuppliedGradients s = functions.supplied ? functions.supplied(x) : SuppliedGradients{};
  d.df = s.df.empty() ? c.df : s.df;
  d.dg.resize(functions.ncon);
  for (std::size_t j = 0; j < functions.ncon; ++j) d.dg[j] = j < s.dg.size() && !s.dg[j].empty() ? s.dg[j] : c.dg[j];
  if (central) *central = std::move(c);
  return d;
}

conmin::PointDerivatives derivatives_at(const ConminProblem& problem, const std::vector<double>& x,
                                        conmin::PointDerivatives* central) {
  return derivatives_at(verdict_functions(problem), x, central);
}

namespace {

SuppliedGradients supplied_part(const VerdictFunctions& functions, const conmin::PointDerivatives& point) {
  SuppliedGradients s;
  if (functions.objective_gradient) s.df = point.df;
  s.dg.resize(functions.ncon);
  for (std::size_t j = 0; j < functions.ncon; ++j)
    if (functions.constraint_gradient[j]) s.dg[j] = point.dg[j];
  return s;
}

}  // namespace

SuppliedGradients supplied_gradients(const ConminProblem& problem, const conmin::PointDerivatives& point) {
  return supplied_part(verdict_functions(problem), point);
}

ConminVerdict conmin_verdict(const ConminProblem& problem, const conmin::Summary& s) {
  return conmin_verdict(verdict_functions(problem), s);
}

ConminVerdict conmin_verdict(const VerdictFunctions& problem, const conmin::Summary& s) {
  ConminVerdict v;
  v.constraint_names = problem.constraint_names;
  v.tolerances = conmin::tolerances_of_run(s.effective_options);
  const auto& tol = v.tolerances;
  const auto& flags = problem.constraint_gradient;
  const bool any_constraint = std::find(flags.begin(), flags.end(), true) != flags.end();
  const bool all_constraints = std::find(flags.begin(), flags.end(), false) == flags.end();
  const bool any_supplied = problem.objective_gradient || any_constraint;
  const bool all_supplied = problem.objective_gradient && all_constraints;
  v.gradients_used = all_supplied ? "supplied" : any_supplied ? "supplied where given, central differences otherwise"
                                                              : "central differences";
  conmin::PointDerivatives central;
  conmin::PointDerivatives point;
  try {
    point = derivatives_at(problem, s.x, &central);
  } catch (const std::runtime_error& e) {
    v.checked = false;
    v.verdict.kind = conmin::VerdictKind::not_checked;
    v.verdict.text = std::string("not checked: ") + e.what();
    v.stop = conmin::stop_sentence(s, v.verdict.kind);
    v.headline = v.stop + "; verdict: " + v.verdict.text;
    return v;
  }
  const SuppliedGradients supplied = supplied_part(problem, point);
  v.wrong_gradient = conmin::compare_gradients(supplied.df, supplied.dg, central.df, central.dg, tol.gradient);
  if (v.wrong_gradient.empty()) {
    v.verdict = conmin::first_order_verdict(point, tol, problem.variable_names, problem.constraint_names);
  } else {
    // A supplied gradient that disagrees with the functions cannot certify anything: the check is
    // made with central differences and the verdict names the wrong entry.
    v.gradients_used = "central differences (the supplied gradients are wrong at this point)";
    v.verdict = conmin::first_order_verdict(central, tol, problem.variable_names, problem.constraint_names);
    const std::string wrong =
        "the supplied gradient is wrong (" + mismatch_text(problem.variable_names, problem.constraint_names, v.wrong_gradient.front()) + ")";
    if (v.verdict.kind == conmin::VerdictKind::infeasible)
      v.verdict.text += "; also " + wrong;
    else {
      v.verdict.text = "stopped, not an optimum: " + wrong + "; with central differences: " +
                       (v.verdict.kind == conmin::VerdictKind::kkt_point ? std::string("the point passes the KKT check")
                                                                         : v.verdict.text);
      v.verdict.kind = conmin::VerdictKind::not_optimal;
    }
  }
  v.point = v.wrong_gradient.empty() ? std::move(point) : std::move(central);
  v.stop = conmin::stop_sentence(s, v.verdict.kind);
  v.headline = v.stop + "; verdict: " + v.verdict.text;
  return v;
}

json verdict_json(const ConminProblem& problem, const ConminVerdict& v) { return verdict_json(problem.variable_names, v); }

json verdict_json(const std::vector<std::string>& names, const ConminVerdict& v) {
  const auto& k = v.verdict.kkt;
  json multipliers = json::array();
  for (const auto& m : k.multipliers)
    multipliers.push_back({{"name", multiplier_label(names, v.constraint_names, m)},
                           {"kind", m.kind == conmin::Multiplier::Kind::constraint ? "constraint"
                                    : m.kind == conmin::Multiplier::Kind::lower_bound ? "lower_bound" : "upper_bound"},
                           {"index", m.index + 1}, {"value", m.value}, {"slack", m.slack}});
  json wrong = json::array();
  for (const auto& m : v.wrong_gradient)
    wrong.push_back({{"function", function_name(m.function)}, {"variable", names[static_cast<std::size_t>(m.variable)]},
                     {"supplied", m.supplied}, {"central_difference", m.central}, {"relative_error", m.error}});
  json kkt = {{"multipliers", multipliers}, {"residual", k.residual}, {"stationarity", k.stationarity},
              {"stationarity_relative", k.stationarity_relative}, {"gradient_norm", k.gradient_norm},
              {"max_violation", k.max_violation}, {"worst_violated", k.worst_violated},
              {"complementarity", k.complementarity}, {"complementarity_relative", k.complementarity_relative},
              {"gradients", v.gradients_used}};
  json tolerated = json::array();
  for (const int j : k.tolerated) tolerated.push_back(conmin::constraint_label(j, v.constraint_names));
  kkt["feasibility_tolerance"] = {{"CTMIN", v.tolerances.feasibility}, {"CTLMIN", v.tolerances.feasibility_linear},
                                  {"bounds", v.tolerances.bound_feasibility}};
  kkt["within_tolerance"] = tolerated;
  if (!v.checked) kkt = nullptr;
  return {{"verdict", {{"kind", kind_name(v.verdict.kind)}, {"text", v.verdict.text}, {"stop", v.stop},
                       {"success", v.success()}, {"wrong_gradients", wrong}}},
          {"kkt", kkt}};
}

std::string verdict_text(const ConminProblem& problem, const ConminVerdict& v) {
  propopt_common::OutputText out;
  const auto& k = v.verdict.kkt;
  out << "\n\n     VERDICT (propopt: first-order optimality check at the final point, after CONMIN's run)\n"
      << "     " << v.stop << "\n"
      << "     verdict: " << v.verdict.text << "\n";
  if (!v.checked) return out.str();
  out << "     gradients: " << v.gradients_used << " (central differences: 2*NDV extra evaluations, not in trace.csv)\n"
      << "     largest violation:      " << formatted(k.max_violation, kVerdictDigits) << (k.worst_violated.empty() ? "" : " (" + k.worst_violated + ")")
      << "; tolerated: CTMIN = " << formatted(v.tolerances.feasibility, kVerdictDigits) << " (CTLMIN = " << formatted(v.tolerances.feasibility_linear, kVerdictDigits)
      << " linear), as CONMIN itself\n"
      << "     stationarity residual:  ||grad f + sum lambda grad g||_inf = " << formatted(k.stationarity, kVerdictDigits) << " ("
      << formatted(100.0 * k.stationarity_relative, kVerdictDigits) << "% of the objective's sensitivity, each variable scaled by max(1, |x_i|); ||grad f||_inf = "
      << formatted(k.gradient_norm, kVerdictDigits) << ")\n"
      << "     complementarity:        max |lambda * slack| = " << formatted(k.complementarity, kVerdictDigits) << "\n";
  if (k.multipliers.empty()) out << "     multipliers: none (no constraint or bound near active)\n";
  for (const auto& m : k.multipliers)
    out << "     multiplier of " << multiplier_label(problem.variable_names, problem.constraint_names, m) << " = "
        << formatted(m.value, kVerdictDigits) << "  (slack " << formatted(m.slack, kVerdictDigits) << ")\n";
  for (const auto& m : v.wrong_gradient) out << "     wrong gradient: " << mismatch_text(problem.variable_names, problem.constraint_names, m) << "\n";
  return out.str();
}

}  // namespace propopt
