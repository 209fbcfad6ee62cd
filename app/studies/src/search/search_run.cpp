#include "propopt/studies/search/search_run.hpp"

#include <cmath>

#include "propopt/base/errors.hpp"
#include "propopt/studies/optimize/optimize_analysis.hpp"
#include "propopt/studies/paper/figure5_band.hpp"
#include "propopt/studies/paper/reproduce.hpp"
#include "propopt/studies/paper/significance.hpp"

namespace propopt {
namespace {

CalibrationResult fit_stage(const OptimizationCase& c, const FitStage& stage, const PaperTables& paper) {
  switch (stage.target) {
    case SearchTarget::metal: return calibrate(c, stage.parameters, paper_metal_targets(paper));
    case SearchTarget::figure5_metal: {
      std::vector<CalibrationTarget> targets = paper_metal_targets(paper);
      for (const auto& t : paper_figure5_metal_targets(paper)) targets.push_back(t);
      return calibrate(c, stage.parameters, targets);
    }
    case SearchTarget::figure5_band: return calibrate_to_figure5_band(c, stage.parameters.front(), paper, 1);
  }
  throw std::logic_error("unknown fit target");
}

ReproduceSettings reproduce_settings(const SearchSpace& space, const SearchRunSettings& s) {
  ReproduceSettings rs;
  rs.tables = space.tables;
  rs.table1_beta75_deg = s.table1_beta75_deg;
  rs.landscape_points = s.landscape_points;
  rs.line_points = s.line_points;
  rs.restart_from_grid_best = s.restart_from_grid_best;
  rs.sweep = false;
  rs.constrained_study = false;
  rs.figures = false;
  return rs;
}

// Our model's objective quantity at `angles` (NaN when the angles are missing or the analysis fails).
double quantity_at(const PlyEvaluator& evaluate, Objective o, const std::vector<double>& angles, std::size_t n) {
  if (angles.size() != n) return std::nan("");
  try {
    return objective_quantity(o, evaluate(angles));
  } catch (const AnalysisError&) {
    return std::nan("");
  }
}

std::vector<double> published_angles(const PaperRow& row) {
  std::vector<double> a;
  if (row.theta1_deg) a.push_back(*row.theta1_deg);
  if (row.theta2_deg) a.push_back(*row.theta2_deg);
  return a;
}

RunRecord run_record(const OptimizationRun& run, const OptimizationSettings& settings, const CoupledAnalysis& analysis,
                     const std::vector<PaperTables>& draws, EvaluationMemo& memo) {
  RunRecord r;
  r.table = run.spec.table;
  r.objective = std::string(paper_name(run.spec.objective));
  r.theta_deg = run.conmin.optimum_deg;
  r.optimum = run.conmin.analysis_failed ? std::nan("") : run.conmin.objective_quantity();
  r.initial = objective_quantity(run.spec.objective, run.metal);
  r.best = run.best_quantity();
  // F = sign * scale * quantity (optimize_settings.hpp): the threshold in the quantity's units.
  const double scale = std::abs(settings.formulation.objective_scale);
  r.threshold = conmin_stopping_threshold(settings.conmin.delfun, settings.conmin.dabfun, run.conmin.F_start,
                                          run.conmin.F_optimum) /
                (scale > 0.0 ? scale : 1.0);
  r.significant = run.significance.significant;
  r.at_published = run.at_published ? objective_quantity(run.spec.objective, *run.at_published) : std::nan("");
  const LaminateSpec laminate = analysis.config().stack(run.spec.laminate);
  const PlyEvaluator evaluate = ply_evaluator(analysis, laminate, run.spec.op, &memo);
  for (const auto& paper : draws) {
    const PaperRow& row = paper.optimization(r.table, r.objective);
    r.at_draws.push_back(quantity_at(evaluate, run.spec.objective, published_angles(row), laminate.variables.size()));
  }
  return r;
}

double rms(const std::vector<double>& r) {
  if (r.empty()) return std::nan("");
  double s = 0.0;
  for (double x : r) s += x * x;
  return std::sqrt(s / static_cast<double>(r.size()));
}

}  // namespace

FitOutcome run_fit_stages(const OptimizationCase& c, const std::vector<FitStage>& stages, const PaperTables& paper) {
  FitOutcome out{c, {}, {}, ""};
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const CalibrationResult r = fit_stage(out.fitted, stages[i], paper);
    out.fitted = r.calibrated;
    for (const auto& v : r.values) out.values.emplace_back(v.key, v.after);
    out.residuals.insert(out.residuals.end(), r.fit.residuals.begin(), r.fit.residuals.end());
    if (!r.fit.converged) {
      out.failure = "calibration did not converge (fit[" + std::to_string(i) + "], " +
                    std::string(to_string(stages[i].target)) + ": " + r.fit.message + ")";
      return out;
    }
  }
  return out;
}

CombinationRecord run_combination(const SearchSpace& space, std::size_t k, const OptimizationCase& base,
                                  const PaperTables& paper, const SearchRunSettings& s) {
  CombinationRecord rec;
  rec.index = k;
  const std::vector<CaseSetting> settings = space.combination(k);
  rec.settings = combination_text(settings);
  rec.fit_residual = std::nan("");
  std::vector<PaperTables> draws;
  for (int d = 0; d < s.null.draws; ++d) draws.push_back(null_paper(paper, s.null, d));
  try {
    OptimizationCase c = base;
    for (const auto& h : settings) apply_search_setting(c, h);
    const FitOutcome fit = run_fit_stages(c, space.fit, paper);
    rec.fitted = fit.values;
    rec.fit_residual = rms(fit.residuals);
    if (!fit.failure.empty()) {
      rec.status = fit.failure;
      return rec;
    }
    VariantResult v;
    v.name = "search";
    const CoupledAnalysis analysis(fit.fitted.analysis_case);
    EvaluationMemo memo;
    run_variant_tables(v, fit.fitted, analysis, paper, reproduce_settings(space, s), 1, memo);
    for (const auto& run : v.runs) rec.runs.push_back(run_record(run, fit.fitted.settings, analysis, draws, memo));
  } catch (const Interrupted&) {
    throw;
  } catch (const DivergenceError& e) {
    rec.status = std::string("divergence: ") + e.what();
  } catch (const AnalysisError& e) {
    rec.status = std::string("analysis failed: ") + e.what();
  } catch (const InputError& e) {
    rec.status = std::string("case rejected: ") + e.what();
  }
  if (!rec.ok()) rec.runs.clear();
  return rec;
}

}  // namespace propopt
