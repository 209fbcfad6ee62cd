#include "optimize_output.hpp"

#include "json_numbers.hpp"

#include <cmath>
#include <cstdio>

namespace propopt {
namespace {

nlohmann::json coefficients_json(const PropellerCoefficients& c) {
  return {{"CT", number_or_null(c.CT)}, {"CP", number_or_null(c.CP)}, {"eta", number_or_null(c.eta)}};
}

std::string g17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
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
  return j;
}

std::string history_csv(const PlyOptimizationResult& r) {
  std::string out = "call,kind";
  for (const auto& v : r.problem.variables) out += ',' + v + "_deg";
  out += ",obj,CT,CP,eta,infog,iter\n";
  for (const auto& c : r.calls) {
    out += std::to_string(c.call) + (c.gradient ? ",grad" : ",obj");
    for (double x : c.x_deg) out += ',' + g17(x);
    out += ',' + g17(c.F) + ',' + g17(c.coefficients.CT) + ',' + g17(c.coefficients.CP) + ',' + g17(c.coefficients.eta);
    out += std::string(",") + (c.finite_difference ? "1" : "0") + ',' + std::to_string(c.iter) + '\n';
  }
  return out;
}

}  // namespace propopt
