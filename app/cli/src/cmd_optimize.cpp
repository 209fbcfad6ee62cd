// propopt optimize: one ply-angle optimization of the paper (a row of Tables 1-3). CONMIN with
// side constraints -90 <= theta <= 90 only, its own finite-difference gradients, on the coupled
// analysis. Writes DIR/result.json, DIR/history.csv and DIR/conmin_report.txt (legacy format).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/case_formats/design_constraints.hpp"
#include "propopt/cli/case_options.hpp"
#include "propopt/cli/commands.hpp"
#include "propopt/cli/optimize_command.hpp"
#include "propopt/common/printable.hpp"
#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/runtime/atomic_output.hpp"
#include "propopt/studies/optimize/design_evaluation.hpp"
#include "propopt/studies/optimize/optimize.hpp"
#include "propopt/studies/optimize/optimize_analysis.hpp"
#include "propopt/studies/optimize/optimize_case.hpp"
#include "propopt/studies/optimize/optimize_output.hpp"
#include "propopt/studies/paper/significance.hpp"

namespace propopt {
namespace {

struct OptimizeArgs {
  CaseOptions case_options;
  std::string objective;
  double J = std::numeric_limits<double>::quiet_NaN();
  double beta75 = std::numeric_limits<double>::quiet_NaN();
  std::string start;
  std::string out;
  int threads = 0;
  // Design-constraint flags (design_constraints.hpp: ConstraintFlags), given when counted.
  double tsai_wu_sf = 0, max_stress_sf = 0, max_tip_deflection = 0, frequency_margin = 0;
  std::string min_CT;
  int per_rev = 1;
};

ConstraintFlags constraint_flags(const OptimizeArgs& a, const CLI::App& cmd) {
  ConstraintFlags f;
  if (cmd.count("--tsai-wu-sf")) f.tsai_wu_sf = a.tsai_wu_sf;
  if (cmd.count("--max-stress-sf")) f.max_stress_sf = a.max_stress_sf;
  if (cmd.count("--max-tip-deflection")) f.max_tip_deflection_m = a.max_tip_deflection;
  if (cmd.count("--min-CT")) f.min_CT = a.min_CT;
  if (cmd.count("--frequency-margin")) f.frequency_margin = a.frequency_margin;
  if (cmd.count("--per-rev")) f.per_rev = a.per_rev;
  return f;
}

std::string angles_text(const std::vector<std::string>& names, const std::vector<double>& deg) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i] + " = " + std::to_string(deg[i]);
  return s;
}

void run_optimize(const OptimizeArgs& a, const CLI::App& cmd) {
  // Everything is validated before anything is computed or written.
  const Objective objective = parse_objective(a.objective);
  const std::string& file = a.case_options.case_file;
  OptimizationCase oc = load_optimization_case(file.empty() ? std::nullopt : std::optional<std::filesystem::path>(file),
                                                 a.case_options.allow_large);
  apply_overrides(oc, a.case_options.settings());
  const Case& c = oc.analysis_case;
  const LaminateSpec& laminate = c.laminate;
  if (laminate.variables.empty())
    throw InputError("--laminate \"" + laminate.text + "\" has no variable ply angle (write e.g. [0/90/theta]s)");
  const OperatingCondition def = c.default_condition();
  const OperatingCondition op = validated_condition(cmd.count("--J") ? a.J : def.J,
                                                    cmd.count("--beta75") ? a.beta75 : def.beta75_deg);
  OptimizationSettings settings = oc.settings;
  if (!a.start.empty()) settings.start_deg = parse_angle_list(a.start, "--start");
  if (a.threads > 0) settings.fd_threads = a.threads;
  if (!a.start.empty() && settings.start_deg.size() != laminate.variables.size())
    throw InputError("--start has " + std::to_string(settings.start_deg.size()) + " angles, the laminate " +
                     laminate.text + " has " + std::to_string(laminate.variables.size()) + " free angles");
  const PlyOptimizationProblem problem{objective, laminate.variables,
                                       start_angles(settings, laminate.variables.size()),
                                       ranges::ply_angle_deg.lo, ranges::ply_angle_deg.hi};
  // Design constraints: the case's list, then the flags' (design_constraints.hpp).
  for (auto& k : constraints_from_flags(constraint_flags(a, cmd))) settings.constraints.push_back(std::move(k));
  check_case_supports(settings.constraints, c.material.strengths.has_value(), c.material_density_given);
  settings.check_final_point = true;  // the verdict of the final point (1 + 2 NDV more analyses, after the run)

  OutputDir out(a.out);  // the inputs read: locks --out before the run; nothing reaches it before commit()
  const CoupledAnalysis analysis(c);
  std::cerr << "optimize: " << cli_name(objective) << " of " << propopt_common::printable(laminate.text) << " at J = " << op.J
            << ", beta75 = " << op.beta75_deg << " deg, start " << angles_text(problem.variables, problem.start_deg)
            << '\n';
  const PropellerCoefficients metal = coefficients_of(analysis.run_metal(op));
  resolve_bounds(settings.constraints, metal.CT, c.propeller.blades, c.operating.rpm);
  const PlyOptimizationResult r =
      settings.constraints.empty()
          ? optimize_plies(problem, settings, ply_evaluator(analysis, laminate, op))
          : optimize_plies(problem, settings, settings.constraints,
                           design_evaluator(analysis, laminate, op, settings.constraints));

  const OptimizationContext context{laminate.text, op, metal, settings};
  nlohmann::json result = result_json(r, context);
  // The flat-objective rule (significance.hpp), its improvement test: one run has no grid over the
  // design space, so the variation test is left to propopt reproduce.
  const Significance sig = assess_significance({is_maximized(objective), r.objective_quantity(),
                                                objective_quantity(objective, metal), -INFINITY, INFINITY, r.F_start,
                                                settings.conmin.delfun, settings.conmin.dabfun});
  result["significant"] = !r.analysis_failed && sig.significant;
  result["significance"] = significance_json(sig, result["significant"].get<bool>());
  result["significance"]["variation_over_design_space"] = "not assessed (no grid; propopt reproduce assesses it)";
  result["verdict"] = {{"stop", r.stop}, {"text", r.verdict.text}, {"success", r.verdict.kind == conmin::VerdictKind::kkt_point}};
  out.write("result.json", result.dump(2) + "\n");
  out.write("history.csv", history_csv(r));
  out.write("conmin_report.txt", r.legacy_report);
  out.commit();
  std::cerr << "optimize: " << r.termination << " after " << r.iterations << " iterations, " << r.analyses
            << " analyses: " << angles_text(problem.variables, r.optimum_deg) << ", " << quantity_name(objective)
            << " = " << r.objective_quantity() << " (metallic " << objective_quantity(objective, metal) << ")\n"
            << "optimize: " << r.stop << "; verdict: " << r.verdict.text << '\n';
  for (std::size_t k = 0; k < r.constraints.size() && k < r.design_at_optimum.g.size(); ++k)
    std::cerr << "optimize: g" << k + 1 << " (" << propopt_common::printable(r.constraints[k].name()) << ") = " << r.design_at_optimum.g[k]
              << (std::find(r.active.begin(), r.active.end(), static_cast<int>(k)) != r.active.end() ? ", active" : "")
              << '\n';
  if (r.analysis_failed && !std::isfinite(r.at_start.CT))
    throw AnalysisError(r.failure + "; it failed at the start design " + angles_text(problem.variables, r.optimum_deg) +
                        ", so there is no good design (files written to " + a.out + ")");
  if (r.analysis_failed)
    throw AnalysisError(r.failure + "; the optimization stopped at the last good design " +
                        angles_text(problem.variables, r.optimum_deg) + " (written to " + a.out + ")");
}

}  // namespace

void register_optimize_command(CLI::App& app) {
  auto args = std::make_shared<OptimizeArgs>();
  auto* cmd = app.add_subcommand("optimize", "CONMIN on the coupled analysis: one row of the paper's Tables 1-3");
  args->case_options.add_to(*cmd, "stacking sequence with variables, e.g. \"[0/90/theta]s\" or "
                                  "\"[0/90/theta1/theta2]s\" (default: the case's)");
  cmd->add_option("--objective", args->objective, "max-CT, min-CP or max-eta")->required();
  cmd->add_option("--J", args->J, "advance ratio J = V/(n D) in " + ranges::advance_ratio.text() + " (default: the case's)");
  cmd->add_option("--beta75", args->beta75, "blade angle at 0.75 R in degrees, in " + ranges::beta75_deg.text() +
                                                " (default: the case's)");
  cmd->add_option("--start", args->start, "start angles in degrees, comma-separated (default 0 for each: "
                                          "the middle of -90..90, no bending-twisting coupling)");
  auto& k = *args;
  cmd->add_option("--tsai-wu-sf", k.tsai_wu_sf, "constraint: largest Tsai-Wu index of any ply <= 1/SF (SF in " +
                                                ranges::safety_factor.text() + "; needs material.strengths and material.density)");
  cmd->add_option("--max-stress-sf", k.max_stress_sf, "constraint: largest max-stress index of any ply <= 1/SF");
  cmd->add_option("--max-tip-deflection", k.max_tip_deflection, "constraint: |tip deflection| <= this (m, > 0)");
  cmd->add_option("--min-CT", k.min_CT, "constraint: C_T >= this (a number in " + ranges::min_CT.text() + ") or \"metal\" (the metal blade's)");
  cmd->add_option("--frequency-margin", k.frequency_margin, "constraint: first natural frequency >= (1 + margin) "
                                                            "per_rev B rpm/60 (margin in " + ranges::frequency_margin.text() + "; needs material.density)");
  cmd->add_option("--per-rev", k.per_rev, "the multiple k of the blade-passing frequency for --frequency-margin (1..20, default 1)");
  cmd->add_option("--threads", args->threads, "threads of the finite-difference gradient (0 = automatic)");
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->callback([args, cmd] { run_optimize(*args, *cmd); });
}

}  // namespace propopt
