#include "propopt/studies/paper/reproduce.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <set>
#include <thread>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/common/number_text.hpp"
#include "propopt/studies/optimize/optimize_analysis.hpp"
#include "propopt/studies/paper/figure5_band.hpp"
#include "propopt/studies/paper/identifiability_probe.hpp"
#include "propopt/studies/parallel.hpp"

namespace propopt {

void check_table1_beta75(double deg) {
  if (!ranges::beta75_deg.contains(deg))
    throw InputError("--table1-beta75 must be in " + ranges::beta75_deg.text() + " degrees");
}

TableOptimization table_optimization(const TableCase& tc, const LaminateSpec& laminate, const OptimizationSettings& base) {
  OptimizationSettings settings = base;
  settings.fd_threads = 1;  // the runs themselves go in parallel
  return {{tc.objective, laminate.variables, start_angles(base, laminate.variables.size()), ranges::ply_angle_deg.lo,
           ranges::ply_angle_deg.hi},
          settings};
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

using propopt_common::decimals;
using propopt_common::formatted;
using propopt_common::significant;

std::string seconds_text(double seconds) { return formatted(seconds, decimals(2)) + " s"; }

void say(const ReproduceSettings& s, const std::string& line) {
  if (s.progress) s.progress(line);
}

void validate(const ReproduceSettings& s) {
  for (const auto& v : s.variants)
    if (v != "all") (void)variant_named(v);
  if (s.variants.empty()) throw InputError("--variants: at least one of " + variant_names());
  for (const auto& t : s.tables)
    if (t != "1" && t != "2" && t != "3") throw InputError("--tables: '" + t + "' is not one of 1, 2, 3");
  if (s.landscape_points < 3 || s.landscape_points > 721)
    throw InputError("--grid must be in 3..721 points per axis (got " + std::to_string(s.landscape_points) + ")");
  if (s.line_points < 3 || s.line_points > 3601) throw InputError("line points must be in 3..3601");
  if (!(s.flat_fraction > 0.0 && s.flat_fraction <= 1.0))
    throw InputError("--flat-fraction must be in (0, 1] (got " + std::to_string(s.flat_fraction) + ")");
  if (s.oracle_points < 2 || !(s.oracle_radius_deg > 0.0)) throw InputError("the oracle grid needs >= 2 points and a radius > 0");
  check_table1_beta75(s.table1_beta75_deg);
  for (const auto& p : s.calibration_parameters) (void)calibration_parameter(p);
  if (s.sensitivity_variant) try {
      (void)variant_named(*s.sensitivity_variant);
    } catch (const InputError&) {
      throw InputError("--sensitivity: '" + *s.sensitivity_variant + "' is not one of " + variant_names());
    }
}

bool better(Objective o, double a, double b) { return is_maximized(o) ? a > b : a < b; }

GridAxis oracle_axis(double centre, const ReproduceSettings& s) {
  const double lo = std::max(ranges::ply_angle_deg.lo, centre - s.oracle_radius_deg);
  const double hi = std::min(ranges::ply_angle_deg.hi, centre + s.oracle_radius_deg);
  return {lo, hi, s.oracle_points};
}

// The flat-objective rule for one optimization: the objective's range over the whole grid and the
// best optimum found (CONMIN, restart, grids) against the metal blade, with the run's DELFUN/DABFUN.
Significance significance_of(const OptimizationRun& run, const Landscape& landscape, const OptimizationSettings& settings,
                             double flat_fraction) {
  SignificanceInput in;
  GridSample grid;
  grid.flat_fraction = flat_fraction;
  grid.failed = landscape.failures();
  in.maximize = is_maximized(run.spec.objective);
  in.optimum = run.conmin.analysis_failed ? std::nan("") : run.conmin.objective_quantity();
  in.initial = objective_quantity(run.spec.objective, run.metal);
  in.space_min = INFINITY;
  in.space_max = -INFINITY;
  for (std::size_t i = 0; i < landscape.values.size(); ++i) {
    if (landscape.failed[i]) continue;
    const double q = objective_quantity(run.spec.objective, landscape.values[i]);
    grid.values.push_back(q);
    in.space_min = std::min(in.space_min, q);
    in.space_max = std::max(in.space_max, q);
  }
  in.F_start = run.conmin.F_start;
  in.delfun = settings.conmin.delfun;
  in.dabfun = settings.conmin.dabfun;
  return assess_significance(in, grid);
}

// CONMIN from the default start, the oracle near its answer, CONMIN again from the grid's best point,
// and our model at the paper's published angles.
OptimizationRun run_one(const TableCase& tc, const CoupledAnalysis& analysis, const LaminateSpec& laminate,
                        const Landscape& landscape, const PaperTables& paper, const OptimizationSettings& base,
                        const ReproduceSettings& s, EvaluationMemo& memo) {
  OptimizationRun run;
  run.spec = tc;
  run.metal = coefficients_of(analysis.run_metal(tc.op));
  const PlyEvaluator evaluate = ply_evaluator(analysis, laminate, tc.op, &memo);
  const auto [problem, settings] = table_optimization(tc, laminate, base);
  run.conmin = optimize_plies(problem, settings, evaluate);

  const GridAxis a1 = oracle_axis(run.conmin.optimum_deg[0], s);
  std::optional<GridAxis> a2;
  if (laminate.variables.size() > 1) a2 = oracle_axis(run.conmin.optimum_deg[1], s);
  const Landscape near = compute_landscape(evaluate, a1, a2, 1);
  run.grid_near = best_on_grid(near, tc.objective);
  run.grid_global = best_on_grid(landscape, tc.objective);

  if (s.restart_from_grid_best) {
    PlyOptimizationProblem restart = problem;
    restart.start_deg = run.grid_global.x_deg;
    run.from_grid_best = optimize_plies(restart, settings, evaluate);
  }
  const PaperRow& row = paper.optimization(tc.table, std::string(paper_name(tc.objective)));
  if (row.theta1_deg) run.published_deg.push_back(*row.theta1_deg);
  if (row.theta2_deg) run.published_deg.push_back(*row.theta2_deg);
  if (run.published_deg.size() == laminate.variables.size()) {
    try {
      run.at_published = evaluate(run.published_deg);
    } catch (const AnalysisError&) {
      run.at_published.reset();
    }
  }
  const double ours = run.conmin.analysis_failed ? std::nan("") : run.conmin.objective_quantity();
  const double best = run.best_quantity();
  run.better_optimum_exists = std::isnan(ours) || std::abs(best - ours) > s.better_tolerance * std::abs(ours);
  run.significance = significance_of(run, landscape, base, s.flat_fraction);
  return run;
}

std::string propeller_summary(const Case& c) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "D = %.3f m, %d blades, hub %.2f R, %zu stations, chord scale %.4g, rpm %.0f, rho %.3f kg/m^3; "
                "plate: %s chordwise thickness, pitch axis at %.2f c, %d x %d finite elements; ply E11 = %.4g GPa, "
                "metal blade %s (E = %.4g GPa)",
                c.propeller.diameter, c.propeller.blades, c.propeller.hub_radius_over_R, c.propeller.stations.size(),
                c.propeller.chord_scale, c.operating.rpm, c.operating.rho, to_string(c.structure.chordwise_thickness),
                c.structure.pitch_axis_over_c, c.analysis.elements, c.structure.chord_elements, c.material.E11 / 1e9,
                c.metal.name.c_str(), c.metal.E / 1e9);
  return buf;
}

// The flat-objective rule of every run in the comparison's `significant` column, then the score.
void score_runs(VariantResult& v, const PaperTables& paper, const ReproduceSettings& s) {
  std::set<std::pair<std::string, std::string>> flat;
  std::map<std::pair<std::string, std::string>, std::string> labels;
  for (const auto& r : v.runs) {
    const std::pair<std::string, std::string> key{r.spec.table, std::string(paper_name(r.spec.objective))};
    if (!r.significance.significant) flat.insert(key);
    labels[key] = r.significance.label();
  }
  for (auto& row : v.comparison) {
    if (row.table == "fig5") continue;
    row.significant = flat.count({row.table, row.objective}) ? "no" : "yes";
    row.label = labels[{row.table, row.objective}];
    const auto map = v.landscapes.find(row.table);
    row.failed_analyses = map == v.landscapes.end() ? 0 : static_cast<int>(map->second.failures());
  }
  v.score = score_variant(v.name, v.comparison, determined_numbers(v.definition, paper, s.table1_beta75_deg), flat);
}

// Score, and for a calibrated variant the identifiability probes around its fitted case.
void assess_variant(VariantResult& v, const OptimizationCase& fitted, const CoupledAnalysis& analysis,
                    const PaperTables& paper, const ReproduceSettings& s, EvaluationMemo& memo) {
  score_runs(v, paper, s);
  if (!v.calibration) return;
  std::vector<CalibrationParameter> params;
  for (const auto& cv : v.calibration->values) params.push_back({cv.key, 0.0, 0.0});
  if (v.flexibility)  // probed against the metal targets too: they hardly see it (the band pins it)
    for (const auto& cv : v.flexibility->values) params.push_back({cv.key, 0.0, 0.0});
  std::vector<ProbedEffect> effects;
  for (const auto& r : v.runs)
    if (!r.conmin.analysis_failed)
      effects.push_back({"Table " + r.spec.table + " " + std::string(paper_name(r.spec.objective)) + " % change", r.spec,
                         r.conmin.optimum_deg});
  try {
    v.probes = probe_identifiability(fitted, analysis, params, paper_metal_targets(paper), effects, &memo);
    v.identifiability = analyse_identifiability(*v.probes);
  } catch (const AnalysisError& e) {
    say(s, "[" + v.name + "] identifiability probes failed: " + e.what());
  }
}

// The landscape of every table (Table 1's line, the squares of Tables 2 and 3). Tables with the same
// stacking sequence are computed in one pass over the grid, each laminate's plate factored once for
// all their operating points; every value is the bits of a separate pass.
void compute_table_landscapes(VariantResult& v, const std::vector<TableCase>& cases, const CoupledAnalysis& analysis,
                              std::map<std::string, LaminateSpec>& laminates, const ReproduceSettings& s, int threads,
                              EvaluationMemo& memo) {
  std::vector<std::string> stacks;                        // in the order of first appearance
  std::map<std::string, std::vector<const TableCase*>> tables_of;  // stacking sequence -> one case per table
  for (const auto& tc : cases) {
    if (laminates.count(tc.table)) continue;
    laminates.emplace(tc.table, analysis.config().stack(tc.laminate));
    if (!tables_of.count(tc.laminate)) stacks.push_back(tc.laminate);
    tables_of[tc.laminate].push_back(&tc);
  }
  for (const auto& stack : stacks) {
    const std::vector<const TableCase*>& tables = tables_of.at(stack);
    const LaminateSpec& lam = laminates.at(tables.front()->table);
    std::vector<OperatingCondition> ops;
    for (const TableCase* tc : tables) ops.push_back(tc->op);
    const auto tl = Clock::now();
    const bool line = lam.variables.size() == 1;
    const double lo = ranges::ply_angle_deg.lo, hi = ranges::ply_angle_deg.hi;
    const GridAxis a1{lo, hi, line ? s.line_points : s.landscape_points};
    const std::optional<GridAxis> a2 = line ? std::nullopt : std::optional<GridAxis>(GridAxis{lo, hi, s.landscape_points});
    std::vector<Landscape> maps = compute_landscapes(ply_evaluator(analysis, lam, ops, &memo), ops.size(), a1, a2, threads);
    const double seconds = seconds_since(tl);
    std::string names;
    for (const TableCase* tc : tables) names += (names.empty() ? "" : "+") + tc->table;
    v.timings.push_back({"landscape Table " + names, seconds});
    for (std::size_t t = 0; t < tables.size(); ++t) {
      const Landscape& map = v.landscapes.emplace(tables[t]->table, std::move(maps[t])).first->second;
      say(s, "[" + v.name + "] Table " + tables[t]->table + " landscape: " + std::to_string(map.values.size()) +
                 " points, " + std::to_string(map.analyses) + " analyses (" + std::to_string(map.failures()) +
                 " failed) in " + seconds_text(seconds) +
                 (tables.size() > 1 ? " (one pass for " + std::to_string(tables.size()) + " tables)" : ""));
    }
  }
}

std::vector<ComputedOptimization> computed_optimizations(const std::vector<OptimizationRun>& runs) {
  std::vector<ComputedOptimization> computed;
  for (const auto& r : runs)
    computed.push_back({r.spec.table, r.spec.objective, r.conmin.optimum_deg, r.conmin.objective_quantity(),
                        objective_quantity(r.spec.objective, r.metal)});
  return computed;
}

// The landscapes and the optimizations of `cases` on the analysis (v.landscapes, v.runs); returns
// when the optimizations started (after the landscapes).
Clock::time_point run_table_optimizations(VariantResult& v, const std::vector<TableCase>& cases,
                                          const CoupledAnalysis& analysis, const OptimizationSettings& settings,
                                          const PaperTables& paper, const ReproduceSettings& s, int threads,
                                          EvaluationMemo& memo) {
  std::map<std::string, LaminateSpec> laminates;
  compute_table_landscapes(v, cases, analysis, laminates, s, threads, memo);
  v.runs.resize(cases.size());
  const auto to = Clock::now();
  parallel_for(cases.size(), threads, [&](std::size_t i) {
    v.runs[i] = run_one(cases[i], analysis, laminates.at(cases[i].table), v.landscapes.at(cases[i].table), paper,
                        settings, s, memo);
  });
  return to;
}

VariantResult run_variant(const std::string& name, const OptimizationCase& base, const PaperTables& paper,
                          const ReproduceSettings& s, int threads) {
  const auto t0 = Clock::now();
  VariantResult v;
  v.name = name;
  v.definition = variant_named(name);
  const OptimizationCase fitted = prepare_variant(v, base, paper, s, threads);
  v.timings.push_back({"calibration", seconds_since(t0)});
  const Case& c = fitted.analysis_case;
  v.inflow = bem::to_string(c.analysis.inflow);
  v.propeller_summary = propeller_summary(c);
  const CoupledAnalysis analysis(c);
  EvaluationMemo memo;  // the landscapes', optimizations' and probes' analyses of this case, shared

  if (s.sweep) {
    SweepSpec spec = figure5_sweep_spec({kFigure5Beta75Deg, 25.0}, threads);  // Figs. 5-7 at both blade angles
    spec.keep_going = true;
    const auto ts = Clock::now();
    v.sweep = run_sweep(analysis, spec);
    v.figure5 = figure5_from_sweep(*v.sweep, kFigure5Beta75Deg);
    v.timings.push_back({"sweep (Figs. 5-7)", seconds_since(ts)});
    say(s, "[" + name + "] Figs. 5-7 sweep: " + std::to_string(v.sweep->rows.size()) + " points in " +
               seconds_text(seconds_since(ts)));
  }

  const auto cases = paper_cases(paper, s.table1_beta75_deg, s.tables);
  const auto to = run_table_optimizations(v, cases, analysis, base.settings, paper, s, threads, memo);
  for (const auto& r : v.runs) {
    std::string angles;
    for (double a : r.conmin.optimum_deg) angles += (angles.empty() ? "" : ", ") + formatted(a, decimals(2));
    say(s, "[" + name + "] Table " + r.spec.table + " " + std::string(paper_name(r.spec.objective)) + ": theta = (" +
               angles + ") deg, " + std::string(quantity_name(r.spec.objective)) + " = " +
               formatted(r.conmin.objective_quantity(), decimals(5)) + " (metallic " +
               formatted(objective_quantity(r.spec.objective, r.metal), decimals(5)) + "), " + r.conmin.termination +
               (r.better_optimum_exists ? "; a better optimum exists (grid)" : ""));
  }
  v.timings.push_back({"optimizations (" + std::to_string(cases.size()) + ")", seconds_since(to)});
  say(s, "[" + name + "] nine optimizations in " + seconds_text(seconds_since(to)));

  v.comparison = compare_with_paper(name, paper, computed_optimizations(v.runs), v.figure5);
  const auto tp = Clock::now();
  assess_variant(v, fitted, analysis, paper, s, memo);
  v.timings.push_back({"score and identifiability probes", seconds_since(tp)});
  v.seconds = seconds_since(t0);
  return v;
}

}  // namespace

void run_variant_tables(VariantResult& v, const OptimizationCase& fitted, const CoupledAnalysis& analysis,
                        const PaperTables& paper, const ReproduceSettings& s, int threads, EvaluationMemo& memo) {
  const auto cases = paper_cases(paper, s.table1_beta75_deg, s.tables);
  (void)run_table_optimizations(v, cases, analysis, fitted.settings, paper, s, threads, memo);
  v.comparison = compare_with_paper(v.name, paper, computed_optimizations(v.runs), {});
  score_runs(v, paper, s);
}

OptimizationCase prepare_variant(VariantResult& v, const OptimizationCase& base, const PaperTables& paper,
                                 const ReproduceSettings& s, int threads) {
  const VariantDefinition& def = v.definition;
  OptimizationCase fitted = base;
  for (const auto& h : def.settings) apply_setting(fitted, h);
  v.case_json = written_case_json(fitted);
  v.fitted_case = fitted.analysis_case;
  if (def.targets == FitTargets::none) return fitted;
  std::vector<CalibrationParameter> params;
  for (const auto& p : def.name == "calibrated" ? s.calibration_parameters : def.fitted) params.push_back(calibration_parameter(p));
  v.calibration = calibrate(fitted, params, variant_calibration_targets(def, paper));
  fitted = v.calibration->calibrated;
  std::string values;
  for (const auto& cv : v.calibration->values) values += " " + cv.key + " = " + formatted(cv.after, significant(5));
  say(s, "[" + v.name + "] calibrated to the paper's metallic values" +
             (def.targets == FitTargets::metal_values_and_figure5_metal ? std::string(" and Fig. 5's metal C_T") : "") +
             ":" + values + " (" +
             std::to_string(v.calibration->fit.evaluations) + " fits of the metal blade)");
  if (def.targets == FitTargets::metal_values_then_figure5_band) {
    v.flexibility = calibrate_to_figure5_band(fitted, calibration_parameter(def.flexibility_parameter), paper, threads);
    fitted = v.flexibility->calibrated;
    say(s, "[" + v.name + "] " + v.flexibility->values[0].key + " = " + formatted(v.flexibility->values[0].after, significant(5)) +
               " fitted to Fig. 5's composite C_T band (" + std::to_string(v.flexibility->fit.evaluations) + " sweeps)");
  }
  v.case_json = written_case_json(fitted);
  v.fitted_case = fitted.analysis_case;
  return fitted;
}

double OptimizationRun::best_quantity() const {
  const Objective o = spec.objective;
  double best = grid_global.quantity;
  if (better(o, grid_near.quantity, best)) best = grid_near.quantity;
  if (!conmin.analysis_failed && better(o, conmin.objective_quantity(), best)) best = conmin.objective_quantity();
  if (from_grid_best && !from_grid_best->analysis_failed && better(o, from_grid_best->objective_quantity(), best))
    best = from_grid_best->objective_quantity();
  return best;
}

std::vector<TableCase> paper_cases(const PaperTables& paper, double table1_beta75_deg,
                                   const std::vector<std::string>& tables) {
  std::vector<TableCase> cases;
  for (const std::string table : {"1", "2", "3"}) {
    if (std::find(tables.begin(), tables.end(), table) == tables.end()) continue;
    for (Objective o : kAllObjectives) {
      const PaperRow& row = paper.optimization(table, std::string(paper_name(o)));
      double beta = table == "1" ? table1_beta75_deg : row.beta075_deg.value_or(0.0);
      if (table != "1" && !row.beta075_deg) throw InputError("paper-tables.csv: table " + table + " has no beta");
      cases.push_back({table, o, {row.J, beta}, row.laminate});
    }
  }
  return cases;
}

namespace {

// The constrained study on `host`'s case, with its progress lines.
void run_constrained(ReproductionResult& result, const std::string& host, const Case& host_case,
                     const OptimizationSettings& settings, const ReproduceSettings& s) {
  const auto tc = Clock::now();
  result.constrained =
      run_constrained_study(host, host_case, result.paper, s.tables, settings, s.landscape_points, result.threads);
  if (result.constrained)
    for (const auto& p : result.constrained->points)
      say(s, "[" + host + "] constrained min C_P at Table " + p.table + "'s operating point: theta = (" +
                 formatted(p.conmin.optimum_deg[0], decimals(2)) + ", " + formatted(p.conmin.optimum_deg[1], decimals(2)) + ") deg, C_P = " +
                 formatted(p.conmin.at_optimum.CP, decimals(5)) + ", " + p.conmin.termination + " (study in " +
                 seconds_text(seconds_since(tc)) + ")");
  result.timings.push_back({"constrained study", seconds_since(tc)});
}

// `propopt study sensitivity --variant NAME` on the reproduction's case and tables (already read and
// overridden); the writer draws its images into the reproduction's folder.
SensitivityResult run_sensitivity_study(const std::string& variant, const OptimizationCase& base, const PaperTables& paper,
                                        const ReproduceSettings& s, int threads) {
  SensitivitySettings ss;
  ss.variant = variant;
  ss.table1_beta75_deg = s.table1_beta75_deg;
  ss.threads = threads;
  if (s.progress) ss.progress = [&s](const std::string& line) { s.progress("[sensitivity] " + line); };
  SensitivityResult r = run_sensitivity(base, paper, ss);
  say(s, "[sensitivity] around variant " + variant + ": " + std::to_string(r.rows.size()) + " quantities in " +
             seconds_text(r.seconds));
  return r;
}

// Every variant, the constrained study and the sensitivity study as independent tasks. With more than one thread they run
// concurrently (each task keeps result.threads workers for its own grids), so a variant's serial
// phases (the Levenberg-Marquardt calibrations, the identifiability probes) overlap with another's
// parallel ones. Each task writes only its own slot and its numbers do not depend on the thread
// count or on the other tasks (parallel.hpp), so they are the bits of running it alone. The
// constrained study runs on the proxy's case (else the first variant's); the proxy has no
// calibration, so its case is known before it runs and the study is a task of its own.
void run_variants_and_constrained_study(ReproductionResult& result, const std::vector<std::string>& names,
                                        const OptimizationCase& base, const ReproduceSettings& s) {
  std::mutex progress_mutex;  // one line at a time from concurrent tasks
  ReproduceSettings ls = s;
  if (s.progress)
    ls.progress = [&](const std::string& line) {
      std::lock_guard lock(progress_mutex);
      s.progress(line);
    };
  const auto proxy = std::find(names.begin(), names.end(), "proxy");
  const bool constrained_task = s.constrained_study && proxy != names.end();
  std::optional<Case> host_case;
  if (constrained_task) {
    VariantResult scratch;
    scratch.definition = variant_named("proxy");
    host_case = prepare_variant(scratch, base, result.paper, ls, result.threads).analysis_case;
  }
  // The sensitivity study and the constrained study first: they are the longest tasks, and the last
  // to start would be the last to end.
  const std::size_t sensitivity_task = s.sensitivity_variant ? 1 : 0;
  const std::size_t first_variant = sensitivity_task + (constrained_task ? 1 : 0);
  result.variants.resize(names.size());
  parallel_for(first_variant + names.size(), result.threads, [&](std::size_t i) {
    if (i < sensitivity_task)
      result.sensitivity = run_sensitivity_study(*s.sensitivity_variant, base, result.paper, ls, result.threads);
    else if (i < first_variant)
      run_constrained(result, "proxy", *host_case, base.settings, ls);
    else
      result.variants[i - first_variant] = run_variant(names[i - first_variant], base, result.paper, ls, result.threads);
  });
  if (s.constrained_study && !constrained_task)
    run_constrained(result, result.variants.front().name, result.variants.front().fitted_case, base.settings, ls);
}

}  // namespace

ReproductionResult run_reproduction(const ReproduceSettings& s) {
  validate(s);
  const auto t0 = Clock::now();
  ReproductionResult result;
  result.paper = load_paper_tables(s.paper_tables);
  OptimizationCase base = load_optimization_case(s.case_source);
  result.settings = base.settings;
  (void)paper_cases(result.paper, s.table1_beta75_deg, s.tables);  // every table row is there
  result.threads = worker_count(s.threads, 1u << 16);
  std::vector<std::string> names = s.variants;
  if (std::find(names.begin(), names.end(), "all") != names.end()) names = variant_catalogue_names();
  run_variants_and_constrained_study(result, names, base, s);
  result.seconds = seconds_since(t0);
  return result;
}

}  // namespace propopt
