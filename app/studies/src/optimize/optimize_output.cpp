#include "propopt/studies/optimize/optimize_output.hpp"

#include "propopt/common/number_text.hpp"
#include "propopt/formats/json_numbers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace propopt {
namespace {

using propopt_common::round_trip_number;  // history.csv: every number exactly

nlohmann::json coefficients_json(const PropellerCoefficients& c) {
  return {{"CT", number_or_null(c.CT)}, {"CP", number_or_null(c.CP)}, {"eta", number_or_null(c.eta)}};
}

// The constrained run's part of result.json: each constraint at the optimum (value, bound, g,
// active / violated in CONMIN's sense), the final active set (IC, NAC) and the per-iteration
// active sets and directions.
void add_constraint_results(nlohmann::json& j, const PlyOptimizationResult& r) {
  nlohmann::json list = nlohmann::json::array();
  const auto contains = [](const std::vector<int>& v, int k) { return std::find(v.begin(), v.end(), k) != v.end(); };
  for (std::size_t k = 0; k < r.constraints.size(); ++k) {
    const DesignConstraint& c = r.constraints[k];
    const double g = k < r.design_at_optimum.g.size() ? r.design_at_optimum.g[k] : std::nan("");
    list.push_back({{"number", k + 1},
                    {"type", to_string(c.kind)},
                    {"given_in", c.source},
                    {"constraint", c.name()},
                    {"value", number_or_null(response_value(c, r.design_at_optimum.responses))},
                    {"bound", number_or_null(bound_value(c))},
                    {"g", number_or_null(g)},
                    {"linear", false},
                    {"active", contains(r.active, static_cast<int>(k))},
                    {"violated", contains(r.violated, static_cast<int>(k))}});
  }
  j["constraints"] = list;
  j["constraints_are"] = "g <= 0 feasible; active when CT <= g (CONMIN's thickness), violated when g > CTMIN";
  j["active_set"] = {{"IC", one_based(r.active)}, {"NAC", r.active.size()}, {"violated", one_based(r.violated)},
                     {"active_bounds", r.active_side}};
  const auto& responses = r.design_at_optimum.responses;
  j["responses_at_optimum"] = {{"tsai_wu", number_or_null(responses.tsai_wu)},
                               {"max_stress", number_or_null(responses.max_stress)},
                               {"tip_deflection_m", number_or_null(responses.tip_deflection_m)},
                               {"CT", number_or_null(responses.CT)},
                               {"first_frequency_hz", number_or_null(responses.first_frequency_hz)}};
  nlohmann::json its = nlohmann::json::array();
  for (const auto& it : r.iterations_log) {
    its.push_back({{"iter", it.iter}, {"active", it.active}, {"active_bounds", it.side}, {"direction", it.direction},
                   {"beta", it.beta}, {"violated", it.violated}, {"x_deg", it.x_deg}, {"F", number_or_null(it.F)},
                   {"g", numbers(it.g)}});
  }
  j["iterations_history"] = its;
}

}  // namespace

nlohmann::json result_json(const PlyOptimizationResult& r, const OptimizationContext& ctx) {
  const Objective o = r.problem.objective;
  nlohmann::json optimum_angles = nlohmann::json::object();
  for (std::size_t i = 0; i < r.problem.variables.size(); ++i) optimum_angles[r.problem.variables[i]] = r.optimum_deg[i];
  const double initial = objective_quantity(o, ctx.metal);
  const double start = objective_quantity(o, r.at_start);
  const double optimum = objective_quantity(o, r.at_optimum);
  nlohmann::json j = {
      {"objective", std::string(cli_name(o))},
      {"objective_in_paper", std::string(paper_name(o))},
      {"quantity", std::string(quantity_name(o))},
      {"laminate", ctx.laminate},
      {"J", ctx.op.J},
      {"beta75_deg", ctx.op.beta75_deg},
      {"variables", r.problem.variables},
      {"start_deg", r.problem.start_deg},
      {"optimum_deg", optimum_angles},
      {"optimum_objective", optimum},
      {"conmin_objective_F", r.F_optimum},
      {"initial", coefficients_json(ctx.metal)},
      {"initial_is", "the metallic (isotropic reference) blade at the same operating point, as in the paper"},
      {"start", coefficients_json(r.at_start)},
      {"optimum", coefficients_json(r.at_optimum)},
      {"percent_change", improvement_percent(o, initial, optimum)},
      {"percent_change_is", "100 (optimum - initial) / initial, sign so that an improvement is positive"},
      {"percent_change_vs_start", improvement_percent(o, start, optimum)},
      {"iterations", r.iterations},
      {"analyses", r.analyses},
      {"termination", r.termination},
      {"termination_criteria", r.termination_messages},
      {"settings", to_json(ctx.settings)},
  };
  if (r.analysis_failed) {
    j["analysis_failure"] = r.failure;
    j["optimum_is"] = "the last good design before the analysis failed";
  }
  nlohmann::json subs = nlohmann::json::array();
  for (const auto& s : r.substitutions) subs.push_back({{"name", s.name}, {"given", s.given}, {"used", s.used}, {"rule", s.rule}});
  j["conmin_default_substitutions"] = subs;
  if (!r.constraints.empty()) add_constraint_results(j, r);
  return j;
}

std::string history_csv(const PlyOptimizationResult& r) {
  std::string out = "call,kind";
  for (const auto& v : r.problem.variables) out += ',' + v + "_deg";
  out += ",obj,CT,CP,eta";
  for (std::size_t j = 0; j < r.constraints.size(); ++j) out += ",g" + std::to_string(j + 1);
  out += ",infog,iter\n";
  for (const auto& c : r.calls) {
    out += std::to_string(c.call) + (c.gradient ? ",grad" : ",obj");
    for (double x : c.x_deg) out += ',' + round_trip_number(x);
    out += ',' + round_trip_number(c.F) + ',' + round_trip_number(c.coefficients.CT) + ',' +
           round_trip_number(c.coefficients.CP) + ',' + round_trip_number(c.coefficients.eta);
    for (std::size_t j = 0; j < r.constraints.size(); ++j) out += ',' + (j < c.g.size() ? round_trip_number(c.g[j]) : std::string("nan"));
    out += std::string(",") + (c.finite_difference ? "1" : "0") + ',' + std::to_string(c.iter) + '\n';
  }
  return out;
}

}  // namespace propopt
