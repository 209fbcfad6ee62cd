// The constrained study of `propopt reproduce` (constrained_study.hpp): the runs and the grid.
#include "propopt/studies/optimize/constrained_study.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/case_formats/bem_case.hpp"
#include "propopt/case_formats/case_file.hpp"
#include "propopt/formats/reference_data.hpp"
#include "propopt/studies/optimize/design_evaluation.hpp"
#include "propopt/studies/sweep/landscape.hpp"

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

// CONMIN at one operating point (the grid of every point comes after, in one pass). Returns the
// point and its constraints with the bounds resolved (the metal blade's C_T there).
std::pair<ConstrainedPoint, std::vector<DesignConstraint>> optimize_point(
    const std::string& table, const OperatingCondition& op, const CoupledAnalysis& analysis, const LaminateSpec& laminate,
    const ConstrainedStudySpec& spec, const OptimizationSettings& base) {
  ConstrainedPoint p;
  p.table = table;
  p.op = op;
  const CoupledResult metal = analysis.run_metal(op);
  p.metal = {metal.CT, metal.CP, metal.eta};
  std::vector<DesignConstraint> constraints = spec.constraints;
  const Case& c = analysis.config();
  resolve_bounds(constraints, p.metal.CT, c.propeller.blades, c.operating.rpm);
  OptimizationSettings settings = base;
  settings.fd_threads = 1;
  const PlyOptimizationProblem problem{spec.objective, laminate.variables, start_angles(base, laminate.variables.size()),
                                       ranges::ply_angle_deg.lo, ranges::ply_angle_deg.hi};
  p.conmin = optimize_plies(problem, settings, constraints, design_evaluator(analysis, laminate, op, constraints));
  return {std::move(p), std::move(constraints)};
}

// The grid over the square at every point: each laminate's plate built once for all of them, every
// point's objective and constraints, and its best feasible grid point.
void evaluate_grid(std::vector<ConstrainedPoint>& points, std::vector<DesignOperatingPoint> at,
                   const CoupledAnalysis& analysis, const LaminateSpec& laminate, const ConstrainedStudySpec& spec,
                   int grid_points, int threads) {
  const GridAxis axis{ranges::ply_angle_deg.lo, ranges::ply_angle_deg.hi, grid_points};
  const std::size_t n = axis.values().size(), count = n * n;
  std::vector<std::vector<char>> failed(points.size(), std::vector<char>(count, 0));
  for (auto& p : points) {
    p.axis = axis.values();
    p.grid.assign(count, DesignPoint{});
  }
  const DesignEvaluatorAtPoints evaluate = design_evaluator(analysis, laminate, std::move(at));
  const std::vector<std::size_t> source = for_each_grid_laminate(axis, axis, threads, [&](std::size_t k, std::span<const double> x) {
    auto values = evaluate(x);
    for (std::size_t t = 0; t < points.size(); ++t) {
      if (values[t]) points[t].grid[k] = std::move(*values[t]);
      else failed[t][k] = 1;
    }
  });
  for (std::size_t t = 0; t < points.size(); ++t) {
    ConstrainedPoint& p = points[t];
    for (std::size_t k = 0; k < count; ++k) {
      p.grid[k] = p.grid[source[k]];
      failed[t][k] = failed[t][source[k]];
    }
    p.failed.assign(failed[t].begin(), failed[t].end());
    for (std::size_t k = 0; k < count; ++k) {
      if (p.failed[k] || !all_feasible(p.grid[k])) continue;
      ++p.feasible_points;
      const double q = objective_quantity(spec.objective, p.grid[k].coefficients);
      const bool better = !p.best_feasible ||
                          (is_maximized(spec.objective) ? q > p.best_feasible->quantity : q < p.best_feasible->quantity);
      if (better) p.best_feasible = GridPoint{{p.axis[k % n], p.axis[k / n]}, q};
    }
  }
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
  std::vector<DesignOperatingPoint> at;
  for (const auto& t : chosen) {
    const PaperRow& row = paper.optimization(t, std::string(paper_name(study.spec.objective)));
    const OperatingCondition op{row.J, row.beta075_deg.value_or(0.0)};
    auto [point, constraints] = optimize_point(t, op, analysis, laminate, study.spec, settings);
    study.points.push_back(std::move(point));
    at.push_back({op, std::move(constraints)});
  }
  evaluate_grid(study.points, std::move(at), analysis, laminate, study.spec, grid_points, threads);
  study.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return study;
}

}  // namespace propopt
