// The constrained study of `propopt reproduce` (constrained_study.hpp): the runs and the grid.
#include "constrained_study.hpp"

#include <algorithm>
#include <chrono>

#include "bem_case.hpp"
#include "case_file.hpp"
#include "design_evaluation.hpp"
#include "errors.hpp"
#include "reference_data.hpp"
#include "parallel.hpp"

namespace propopt {

std::filesystem::path default_constrained_study_path() { return reference_dir() / "constrained-study.json"; }

ConstrainedStudySpec load_constrained_study(const std::filesystem::path& file) {
  const nlohmann::json j = read_json_file(file);
  ConstrainedStudySpec s;
  s.file = file;
  try {
    const JsonBlock top(j, "");
    top.reject_unknown({"description", "objective", "laminate", "tables", "material", "optimization"});
    if (top.has("objective")) s.objective = parse_objective(top.text("objective"));
    s.laminate = top.text_or("laminate", s.laminate);
    if (top.has("tables")) s.tables = top.text_list("tables");
    for (const auto& t : s.tables)
      if (t != "2" && t != "3") throw InputError("tables: '" + t + "' is not one of 2, 3 (the two-variable tables)");
    if (top.has("material")) {
      s.material = j.at("material");
      const JsonBlock material(s.material, "material");
      material.reject_unknown({"strengths", "density"});
      if (material.has("strengths")) s.strengths = read_strengths(material.block("strengths"));
      if (material.has("density")) s.density = read_density(material, 0.0);
    }
    if (!top.has("optimization")) throw InputError("optimization.constraints is required");
    s.constraints = read_design_constraints(j.at("optimization"));
  } catch (const InputError& e) {
    throw InputError(file.string() + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": " + e.what());
  }
  return s;
}

namespace {

bool all_feasible(const DesignPoint& d) {
  return std::all_of(d.g.begin(), d.g.end(), [](double g) { return g <= 0.0; });
}

ConstrainedPoint run_point(const std::string& table, const OperatingCondition& op, const CoupledAnalysis& analysis,
                           const LaminateSpec& laminate, const ConstrainedStudySpec& spec,
                           const OptimizationSettings& base, int grid_points, int threads) {
  ConstrainedPoint p;
  p.table = table;
  p.op = op;
  p.metal = PropellerCoefficients{};
  const CoupledResult metal = analysis.run_metal(op);
  p.metal = {metal.CT, metal.CP, metal.eta};
  std::vector<DesignConstraint> constraints = spec.constraints;
  const Case& c = analysis.config();
  resolve_bounds(constraints, p.metal.CT, c.propeller.blades, c.operating.rpm);
  const DesignEvaluator evaluate = design_evaluator(analysis, laminate, op, constraints);
  OptimizationSettings settings = base;
  settings.fd_threads = 1;
  settings.constraints = constraints;
  const PlyOptimizationProblem problem{spec.objective, laminate.variables,
                                       start_angles(base, laminate.variables.size()), -90.0, 90.0};
  p.conmin = optimize_plies(problem, settings, constraints, evaluate);

  // The grid over the square: every point's objective and constraints (-90 and +90 are one
  // laminate, computed once).
  const GridAxis axis{-90.0, 90.0, grid_points};
  p.axis = axis.values();
  const std::size_t n = p.axis.size();
  p.grid.assign(n * n, DesignPoint{});
  std::vector<char> failed(n * n, 0);
  const auto source = [n](std::size_t k) {
    const std::size_t i = k % n == n - 1 ? 0 : k % n, j = k / n == n - 1 ? 0 : k / n;
    return j * n + i;
  };
  parallel_for(n * n, threads, [&](std::size_t k) {
    if (source(k) != k) return;
    try {
      const std::vector<double> x{p.axis[k % n], p.axis[k / n]};
      p.grid[k] = evaluate(x);
    } catch (const AnalysisError&) {
      failed[k] = 1;
    }
  });
  for (std::size_t k = 0; k < n * n; ++k) {
    p.grid[k] = p.grid[source(k)];
    failed[k] = failed[source(k)];
  }
  p.failed.assign(failed.begin(), failed.end());
  for (std::size_t k = 0; k < n * n; ++k) {
    if (p.failed[k] || !all_feasible(p.grid[k])) continue;
    ++p.feasible_points;
    const double q = objective_quantity(spec.objective, p.grid[k].coefficients);
    const bool better = !p.best_feasible ||
                        (is_maximized(spec.objective) ? q > p.best_feasible->quantity : q < p.best_feasible->quantity);
    if (better) p.best_feasible = GridPoint{{p.axis[k % n], p.axis[k / n]}, q};
  }
  return p;
}

}  // namespace

std::optional<ConstrainedStudy> run_constrained_study(const std::string& variant, const Case& variant_case,
                                                      const PaperTables& paper,
                                                      const std::vector<std::string>& tables,
                                                      const OptimizationSettings& settings, int grid_points, int threads) {
  const auto t0 = std::chrono::steady_clock::now();
  ConstrainedStudy study;
  study.variant = variant;
  study.spec = load_constrained_study(default_constrained_study_path());
  std::vector<std::string> chosen;
  for (const auto& t : study.spec.tables)
    if (std::find(tables.begin(), tables.end(), t) != tables.end()) chosen.push_back(t);
  if (chosen.empty()) return std::nullopt;
  // The study's material data added to the variant's case (typed; the stiffness is unchanged).
  Case c = variant_case;
  if (study.spec.strengths) c.material.strengths = study.spec.strengths;
  if (study.spec.density) {
    c.material_density = *study.spec.density;
    c.material_density_given = true;
  }
  check_case_supports(study.spec.constraints, c.material.strengths.has_value(), c.material_density_given);
  const CoupledAnalysis analysis(c);
  const LaminateSpec laminate = c.stack(study.spec.laminate);
  for (const auto& t : chosen) {
    const PaperRow& row = paper.optimization(t, std::string(paper_name(study.spec.objective)));
    const OperatingCondition op{row.J, row.beta075_deg.value_or(0.0)};
    study.points.push_back(run_point(t, op, analysis, laminate, study.spec, settings, grid_points, threads));
  }
  study.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return study;
}

}  // namespace propopt
