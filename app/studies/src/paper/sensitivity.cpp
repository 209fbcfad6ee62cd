#include "propopt/studies/paper/sensitivity.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "propopt/base/errors.hpp"
#include "propopt/common/number_text.hpp"
#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/plot/plot.hpp"
#include "propopt/plot/plot_batch.hpp"
#include "propopt/runtime/atomic_output.hpp"
#include "propopt/studies/optimize/optimize.hpp"
#include "propopt/studies/optimize/optimize_analysis.hpp"
#include "propopt/studies/paper/comparison.hpp"
#include "propopt/studies/paper/figure5_band.hpp"
#include "propopt/studies/paper/hypotheses.hpp"
#include "propopt/studies/paper/reproduce.hpp"
#include "propopt/studies/parallel.hpp"
#include "propopt/studies/sweep/sweep.hpp"

namespace propopt {
namespace {

using Clock = std::chrono::steady_clock;

void add_optimization(const TableCase& tc, const Case& c, const CoupledAnalysis& analysis,
                      const OptimizationSettings& base, PublishedQuantities& out, std::vector<SensitivityRow>& rows) {
  const LaminateSpec laminate = c.stack(tc.laminate);
  const PropellerCoefficients metal = coefficients_of(analysis.run_metal(tc.op));
  const TableOptimization t = table_optimization(tc, laminate, base);
  const PlyOptimizationResult r = optimize_plies(t.problem, t.settings, ply_evaluator(analysis, laminate, tc.op));
  const std::string objective(paper_name(tc.objective));
  if (r.analysis_failed) {
    out.failures.push_back("Table " + tc.table + " " + objective + ": analysis failed (" + r.failure + ")");
    return;
  }
  const double optimum = r.objective_quantity(), initial = objective_quantity(tc.objective, metal);
  rows.push_back({"", "", tc.table, objective, "theta1_deg", r.optimum_deg[0]});
  if (r.optimum_deg.size() > 1) rows.push_back({"", "", tc.table, objective, "theta2_deg", r.optimum_deg[1]});
  rows.push_back({"", "", tc.table, objective, "optimum", optimum});
  rows.push_back({"", "", tc.table, objective, "initial", initial});
  rows.push_back({"", "", tc.table, objective, "pct_change", improvement_percent(tc.objective, initial, optimum)});
}

// Fig. 5's statements (figure5_band.hpp); a failed sweep point throws and is reported by the caller.
void add_figure5(const CoupledAnalysis& analysis, int threads, PublishedQuantities& out) {
  for (const ComputedFigure5& f : figure5_band(analysis, threads)) {
    const std::string q = figure5_quantity(f.J);
    out.rows.push_back({"", "", "fig5", "metallic C_T", q, f.metal_CT});
    out.rows.push_back({"", "", "fig5", "composite C_T range min", q, f.composite_CT_min});
    out.rows.push_back({"", "", "fig5", "composite C_T range max", q, f.composite_CT_max});
  }
}

std::string cli_objective(const std::string& paper_objective) {
  return std::string(cli_name(objective_from_paper_name(paper_objective)));
}

void plot_tornado(const std::vector<SensitivityRow>& rows, const std::string& table, const std::string& objective,
                  const std::string& quantity, const std::string& what, const std::filesystem::path& png,
                  std::vector<std::string>& warnings) {
  const auto bars = swing_bars(rows, table, objective, quantity);
  if (bars.empty()) return;
  plot::LinePlot p;
  p.title = (table == "fig5" ? "Fig. 5 " : "Table " + table + " ") + objective + ": " + what +
            ", one setting at a time";
  p.x_label = "change from the baseline (settings by swing, largest at the top)";
  p.y_label = "";
  // The settings name their own bars on the y axis (no key beside the plot); the axis runs half a
  // bar beyond the first and last so that no bar end sits on the frame.
  p.key = plot::KeyPlace::none;
  p.x_padding = 0.05;
  p.x_zero_line = true;
  p.y_min = 0.5;
  p.y_max = static_cast<double>(bars.size()) + 0.5;
  p.height = std::max(300, 120 + 45 * static_cast<int>(bars.size()));
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const double y = static_cast<double>(bars.size() - i);
    const double lo = std::min(bars[i].low, 0.0), hi = std::max(bars[i].high, 0.0);
    p.curves.push_back({bars[i].setting, {lo, hi}, {y, y}, "linespoints pt 7 ps 1.5", false, {}});
    p.y_tic_labels.push_back({y, bars[i].setting});
  }
  const plot::Result r = plot::render(p, png);
  if (r.failed()) warnings.push_back(png.filename().string() + ": " + r.message);
}

}  // namespace

PublishedQuantities published_quantities(const OptimizationCase& oc, const PaperTables& paper, double table1_beta75_deg,
                                         int threads) {
  PublishedQuantities out;
  const Case& c = oc.analysis_case;
  const auto cases = paper_cases(paper, table1_beta75_deg);
  auto table_failure = [&](std::size_t i, const std::string& why) {
    return "Table " + cases[i].table + " " + std::string(paper_name(cases[i].objective)) + ": " + why;
  };
  // One analysis (mesh, load transfer, metal factorization) for every run of this case; its run()
  // is thread-safe. When it cannot be built, every quantity fails for that reason.
  std::optional<CoupledAnalysis> analysis;
  std::string not_built;
  try {
    analysis.emplace(c);
  } catch (const InputError& e) {
    not_built = e.what();
  } catch (const AnalysisError& e) {
    not_built = e.what();
  }
  if (!analysis) {
    for (std::size_t i = 0; i < cases.size(); ++i) out.failures.push_back(table_failure(i, not_built));
    out.failures.push_back("Fig. 5: " + not_built);
    return out;
  }
  std::vector<std::vector<SensitivityRow>> per_case(cases.size());
  std::vector<PublishedQuantities> notes(cases.size());
  parallel_for(cases.size(), threads, [&](std::size_t i) {
    try {
      add_optimization(cases[i], c, *analysis, oc.settings, notes[i], per_case[i]);
    } catch (const InputError& e) {
      notes[i].failures.push_back(table_failure(i, e.what()));
    } catch (const AnalysisError& e) {
      notes[i].failures.push_back(table_failure(i, e.what()));
    }
  });
  for (std::size_t i = 0; i < cases.size(); ++i) {
    out.rows.insert(out.rows.end(), per_case[i].begin(), per_case[i].end());
    out.failures.insert(out.failures.end(), notes[i].failures.begin(), notes[i].failures.end());
  }
  try {
    add_figure5(*analysis, threads, out);
  } catch (const InputError& e) {
    out.failures.push_back(std::string("Fig. 5: ") + e.what());
  } catch (const AnalysisError& e) {
    out.failures.push_back(std::string("Fig. 5: ") + e.what());
  }
  return out;
}

SensitivityResult run_sensitivity(const SensitivitySettings& s) {
  const PaperTables paper = load_paper_tables(s.paper_tables);
  OptimizationCase base = load_optimization_case(s.case_source);
  return run_sensitivity(base, paper, s);
}

SensitivityResult run_sensitivity(const OptimizationCase& case_read, const PaperTables& paper, const SensitivitySettings& s) {
  std::vector<const UnknownSetting*> chosen;
  if (s.settings.empty())
    for (const auto& u : unknown_settings()) chosen.push_back(&u);
  else
    for (const auto& name : s.settings) chosen.push_back(&unknown_setting(name));
  const auto t0 = Clock::now();
  OptimizationCase base = case_read;
  SensitivityResult result;
  result.baseline = base.file.string();
  if (!s.variant.empty()) {
    VariantResult v;
    v.name = s.variant;
    v.definition = variant_named(s.variant);
    ReproduceSettings rs;
    rs.progress = s.progress;
    base = prepare_variant(v, base, paper, rs, s.threads);
    result.baseline += " as variant " + s.variant;
  }
  auto record = [&](const std::string& setting, const std::string& value, const OptimizationCase& oc) {
    const auto t = Clock::now();
    PublishedQuantities q = published_quantities(oc, paper, s.table1_beta75_deg, s.threads);
    for (auto& r : q.rows) {
      r.setting = setting;
      r.value = value;
      result.rows.push_back(r);
    }
    for (const auto& f : q.failures) result.failures.push_back(setting + " = " + value + ": " + f);
    if (s.progress) {
      const double seconds = std::chrono::duration<double>(Clock::now() - t).count();
      s.progress(setting + " = " + value + ": " + std::to_string(q.rows.size()) + " quantities" +
                 (q.failures.empty() ? "" : ", " + std::to_string(q.failures.size()) + " failures") + " in " +
                 propopt_common::formatted(seconds, propopt_common::decimals(2)) + " s");
    }
  };
  record("baseline", "", base);
  for (const UnknownSetting* u : chosen)
    for (const auto& value : u->values) {
      OptimizationCase oc = base;
      const SettingValue v = varied_value(base.analysis_case, *u, value);
      try {
        apply_setting(oc, {u->key, v});
      } catch (const InputError& e) {
        result.failures.push_back(u->name + " = " + setting_text(v) + ": " + e.what());
        continue;
      }
      record(u->name, setting_text(v), oc);
    }
  result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

std::string sensitivity_csv(const std::vector<SensitivityRow>& rows) {
  std::string out = "setting,value,table,objective,quantity,computed\n";
  for (const auto& r : rows) {
    out += r.setting + ',' + r.value + ',' + r.table + ',' + r.objective + ',' + r.quantity + ',' +
           propopt_common::formatted(r.computed, propopt_common::significant(10)) + '\n';
  }
  return out;
}

std::vector<SwingBar> swing_bars(const std::vector<SensitivityRow>& rows, const std::string& table,
                                 const std::string& objective, const std::string& quantity) {
  auto matches = [&](const SensitivityRow& r) { return r.table == table && r.objective == objective && r.quantity == quantity; };
  const auto base = std::find_if(rows.begin(), rows.end(), [&](const SensitivityRow& r) { return r.setting == "baseline" && matches(r); });
  if (base == rows.end()) return {};
  std::vector<SwingBar> bars;
  std::map<std::string, std::size_t> index;
  for (const auto& r : rows) {
    if (r.setting == "baseline" || !matches(r)) continue;
    const double d = r.computed - base->computed;
    auto [it, added] = index.emplace(r.setting, bars.size());
    if (added) bars.push_back({r.setting, d, d});
    SwingBar& b = bars[it->second];
    b.low = std::min(b.low, d);
    b.high = std::max(b.high, d);
  }
  std::stable_sort(bars.begin(), bars.end(), [](const SwingBar& a, const SwingBar& b) {
    return std::max(std::abs(a.low), std::abs(a.high)) > std::max(std::abs(b.low), std::abs(b.high));
  });
  return bars;
}

std::vector<std::string> write_sensitivity(const SensitivityResult& result, const std::filesystem::path& out,
                                           bool figures) {
  OutputDir dir(out);  // joins the command's run on --out (atomic_output.hpp)
  dir.write("sensitivity.csv", sensitivity_csv(result.rows));
  std::vector<std::string> warnings;
  if (figures) warnings = write_tornado_figures(result.rows, out);
  dir.commit();  // with the figures: all or nothing
  return warnings;
}

std::vector<std::string> write_tornado_figures(const std::vector<SensitivityRow>& rows, const std::filesystem::path& out) {
  std::vector<std::string> warnings;
  plot::Batch batch(2);  // the ten tornadoes by two gnuplot processes (or the reproduction's batch)
  for (const std::string table : {"1", "2", "3"})
    for (const std::string objective : {"max C_T", "min C_P", "max eta"})
      plot_tornado(rows, table, objective, "pct_change", "% change",
                   out / ("tornado_" + table + "_" + cli_objective(objective) + ".png"), warnings);
  plot_tornado(rows, "fig5", "composite C_T range max", figure5_quantity(0.5), "composite C_T max at J = 0.5",
               out / "tornado_fig5.png", warnings);
  for (const auto& f : batch.finish()) warnings.push_back(f.png.filename().string() + ": " + f.message);
  return warnings;
}

}  // namespace propopt
