#include "propopt/studies/search/search_run.hpp"

#include <cmath>
#include <memory>

#include "propopt/base/errors.hpp"
#include "propopt/studies/optimize/optimize_analysis.hpp"
#include "propopt/studies/paper/figure5_band.hpp"
#include "propopt/studies/paper/reproduce.hpp"
#include "propopt/studies/paper/significance.hpp"
#include "propopt/studies/search/search_reuse.hpp"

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

namespace {

// The fit stages of `c` and, when they converge, its coupled analysis: what every combination of one
// analysis key shares (search_reuse.hpp). What they throw is kept, to be thrown to each of them.
void build_shared(SharedAnalysis& a, const OptimizationCase& c, const SearchSpace& space, const PaperTables& paper) {
  try {
    a.fit = run_fit_stages(c, space.fit, paper);
  } catch (const Interrupted&) {
    throw;
  } catch (...) {
    a.fit_error = std::current_exception();
    return;
  }
  if (!a.fit.failure.empty()) return;
  try {
    a.analysis = std::make_unique<const CoupledAnalysis>(a.fit.fitted.analysis_case);
  } catch (const Interrupted&) {
    throw;
  } catch (...) {
    a.analysis_error = std::current_exception();
  }
}

// Lets the key's shared analysis go when the combination ends, however it ends.
struct Release {
  SearchReuse* reuse;
  const std::string& key;
  ~Release() {
    if (reuse) reuse->release(key);
  }
};

}  // namespace

CombinationRecord run_combination(const SearchSpace& space, std::size_t k, const OptimizationCase& base,
                                  const PaperTables& paper, const SearchRunSettings& s, SearchReuse* reuse) {
  CombinationRecord rec;
  rec.index = k;
  const std::vector<CaseSetting> settings = space.combination(k);
  rec.settings = combination_text(settings);
  rec.fit_residual = std::nan("");
  std::vector<PaperTables> draws;
  for (int d = 0; d < s.null.draws; ++d) draws.push_back(null_paper(paper, s.null, d));
  const std::string key = analysis_key(settings);
  const Release release{reuse, key};
  try {
    OptimizationCase c = base;
    for (const auto& h : settings) apply_search_setting(c, h);
    const auto build = [&](SharedAnalysis& a) { build_shared(a, c, space, paper); };
    std::shared_ptr<SharedAnalysis> shared;
    if (reuse) {
      shared = reuse->acquire(key, build);
    } else {
      shared = std::make_shared<SharedAnalysis>();
      build(*shared);
    }
    if (shared->fit_error) std::rethrow_exception(shared->fit_error);
    const FitOutcome& fit = shared->fit;
    rec.fitted = fit.values;
    rec.fit_residual = rms(fit.residuals);
    if (!fit.failure.empty()) {
      rec.status = fit.failure;
      return rec;
    }
    if (shared->analysis_error) std::rethrow_exception(shared->analysis_error);
    // This combination's own CONMIN settings with the shared fitted values (the fit stages apply them so).
    OptimizationCase fitted = c;
    for (const auto& [fitted_key, value] : fit.values) apply_setting(fitted, {fitted_key, value});
    VariantResult v;
    v.name = "search";
    std::unique_lock one_at_a_time(shared->tables, std::defer_lock);
    if (reuse) one_at_a_time.lock();
    run_variant_tables(v, fitted, *shared->analysis, paper, reproduce_settings(space, s), 1, shared->memo);
    for (const auto& run : v.runs) rec.runs.push_back(run_record(run, fitted.settings, *shared->analysis, draws, shared->memo));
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
