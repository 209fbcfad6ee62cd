// The files of `propopt reproduce` (reproduce.hpp: write_reproduction).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "propopt/plot/plot_batch.hpp"
#include "propopt/runtime/atomic_output.hpp"
#include "propopt/studies/optimize/optimize_output.hpp"
#include "propopt/studies/paper/report_md.hpp"
#include "propopt/studies/paper/reproduce.hpp"
#include "propopt/studies/parallel.hpp"

namespace propopt {
namespace {

std::string run_name(const OptimizationRun& r) { return r.spec.table + "_" + std::string(cli_name(r.spec.objective)); }

std::string title_of(const VariantResult& v, const OptimizationRun& r) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "Table %s %s, %s, J %g, beta75 %g (%s)", r.spec.table.c_str(),
                std::string(paper_name(r.spec.objective)).c_str(), r.spec.laminate.c_str(), r.spec.op.J,
                r.spec.op.beta75_deg, v.name.c_str());
  return buf;
}

void collect(std::vector<std::string>& warnings, const plot::Result& r, const std::filesystem::path& png) {
  if (r.failed()) warnings.push_back(png.filename().string() + ": " + r.message);
}

// The two-variable map with CONMIN's path, the paper's optimum, the best grid point and the restart.
void plot_map(const VariantResult& v, const OptimizationRun& r, const std::filesystem::path& png,
              std::vector<std::string>& warnings) {
  std::vector<LandscapeMarker> markers;
  // Marker colours that show on the map's light-to-dark palette and on the white key.
  if (r.published_deg.size() == 2) markers.push_back({"paper's optimum", r.published_deg[0], r.published_deg[1], "points pt 9 ps 2.5 lc rgb '#D55E00'"});
  markers.push_back({"best grid point", r.grid_global.x_deg[0], r.grid_global.x_deg[1], "points pt 4 ps 2.5 lc rgb 'black'"});
  if (r.from_grid_best && !r.from_grid_best->analysis_failed)
    markers.push_back({"CONMIN from the grid's best", r.from_grid_best->optimum_deg[0], r.from_grid_best->optimum_deg[1],
                       "points pt 6 ps 2.5 lw 2 lc rgb '#CC79A7'"});
  collect(warnings, plot_landscape(v.landscapes.at(r.spec.table), r.spec.objective, title_of(v, r), r.conmin.path_deg, markers, png),
          png);
}

// The one-variable line (Table 1): the objective over theta, CONMIN's iterates and the paper's optimum.
void plot_line(const VariantResult& v, const OptimizationRun& r, const std::filesystem::path& png,
               std::vector<std::string>& warnings) {
  const Landscape& line = v.landscapes.at(r.spec.table);
  plot::LinePlot p;
  p.title = title_of(v, r);
  p.x_label = "theta (deg)";
  p.y_label = std::string(quantity_name(r.spec.objective));
  p.x_tic_step = 30;
  plot::Curve curve{std::string(quantity_name(r.spec.objective)) + " of [0/90/theta]s", line.theta1, {}, "lines", false, {}};
  for (const auto& c : line.values) curve.y.push_back(objective_quantity(r.spec.objective, c));
  p.curves.push_back(curve);
  plot::Curve path{"CONMIN iterates", {}, {}, "linespoints pt 7 ps 1.2", false, {}};
  for (const auto& x : r.conmin.path_deg) {
    path.x.push_back(x[0]);
    double y = NAN;
    for (const auto& call : r.conmin.calls)
      if (call.x_deg == x) y = objective_quantity(r.spec.objective, call.coefficients);
    path.y.push_back(y);
  }
  p.curves.push_back(path);
  if (r.at_published && !r.published_deg.empty())
    p.curves.push_back({"paper's optimum angle (our model)", {r.published_deg[0]},
                        {objective_quantity(r.spec.objective, *r.at_published)}, "points pt 8 ps 2.2", false, {}});
  // The metal blade dashed in the colour of the composite curve it compares with.
  p.reference_lines.push_back({"metallic blade", objective_quantity(r.spec.objective, r.metal), false, 0});
  collect(warnings, plot::render(p, png), png);
}

nlohmann::json run_json(const OptimizationRun& r, const OptimizationSettings& settings) {
  const OptimizationContext ctx{r.spec.laminate, r.spec.op, r.metal, settings};
  nlohmann::json j = result_json(r.conmin, ctx);
  j["table"] = r.spec.table;
  j["grid_near"] = {{"x_deg", r.grid_near.x_deg}, {"value", r.grid_near.quantity}};
  j["grid_global"] = {{"x_deg", r.grid_global.x_deg}, {"value", r.grid_global.quantity},
                      {"failed_points", r.significance.grid_failed}};
  if (r.from_grid_best)
    j["restart_from_grid_best"] = {{"x_deg", r.from_grid_best->optimum_deg},
                                   {"value", r.from_grid_best->objective_quantity()},
                                   {"iterations", r.from_grid_best->iterations},
                                   {"analyses", r.from_grid_best->analyses},
                                   {"termination", r.from_grid_best->termination}};
  j["published_deg"] = r.published_deg;
  if (r.at_published) j["model_at_published"] = {{"CT", r.at_published->CT}, {"CP", r.at_published->CP}, {"eta", r.at_published->eta}};
  j["better_optimum_exists"] = r.better_optimum_exists;
  j["significant"] = r.significance.significant;
  j["significance"] = significance_json(r.significance, r.significance.significant);
  j["significance"]["variation_over_design_space"] = r.significance.variation;
  return j;
}

std::string csv_field(const std::string& text) {
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// DIR/variants.csv: each variant's hypothesis, settings, fit targets and score.
std::string variants_csv(const ReproductionResult& res) {
  std::string out = "variant,hypothesis,settings,fit_targets,scored_within_tolerance,scored_total,left_out\n";
  for (const auto& v : res.variants) {
    std::string settings = settings_text(v.definition);
    for (const auto* cal : {&v.calibration, &v.flexibility})
      if (*cal)
        for (const auto& cv : (*cal)->values) {
          char buf[96];
          std::snprintf(buf, sizeof buf, "; %s=%.6g", cv.key.c_str(), cv.after);
          settings += buf;
        }
    out += v.name + ',' + csv_field(v.definition.hypothesis) + ',' + csv_field(settings) + ',' +
           csv_field(fit_targets_text(v.definition, res.paper)) + ',' + std::to_string(v.score.within) + ',' +
           std::to_string(v.score.total) + ',' + csv_field(left_out_text(v.score)) + '\n';
  }
  return out;
}

}  // namespace

std::vector<std::string> write_reproduction(ReproductionResult& res, const ReproduceSettings& s,
                                            const std::filesystem::path& out) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  OutputDir top(out);
  OutputDir histories(out / "histories");
  // Every image of the run is queued and drawn at the end by a few gnuplot processes (one per
  // thread), before report.md, which lists the images that failed.
  plot::Batch figures(worker_count(s.threads, 1u << 16));
  std::vector<std::string> warnings;
  std::string csv;
  nlohmann::json optimizations = nlohmann::json::object();
  for (auto& v : res.variants) {
    const std::filesystem::path folder = v.name == "proxy" ? out : out / v.name;  // made in the staging
    const bool drawn = std::find(s.figure_variants.begin(), s.figure_variants.end(), "all") != s.figure_variants.end() ||
                       std::find(s.figure_variants.begin(), s.figure_variants.end(), v.name) != s.figure_variants.end();
    if (v.sweep && drawn) {
      const auto w = write_sweep_outputs(*v.sweep, folder);
      warnings.insert(warnings.end(), w.begin(), w.end());
    }
    if (s.figures && drawn) {
      // Each image's data and script are written in parallel; the batch draws them.
      std::vector<std::vector<std::string>> per_run(v.runs.size());
      parallel_for(v.runs.size(), s.threads, [&](std::size_t i) {
        const auto& r = v.runs[i];
        const auto png = folder / ("landscape_" + run_name(r) + ".png");
        if (r.conmin.optimum_deg.size() == 2)
          plot_map(v, r, png, per_run[i]);
        else
          plot_line(v, r, png, per_run[i]);
      });
      for (const auto& w : per_run) warnings.insert(warnings.end(), w.begin(), w.end());
    }
    const std::string rows = comparison_csv(v.comparison);
    csv += csv.empty() ? rows : rows.substr(rows.find('\n') + 1);
    for (const auto& r : v.runs) {
      optimizations[v.name][run_name(r)] = run_json(r, res.settings);
      histories.write(v.name + "_" + run_name(r) + ".csv", history_csv(r.conmin));
    }
    if (v.name != "proxy") {
      OutputDir cal(folder);
      cal.write("case.json", v.case_json.dump(2) + "\n");
      cal.commit();
    }
  }
  if (res.constrained) {
    const bool drawn = s.figures;
    for (const auto& p : res.constrained->points) {
      histories.write("constrained_" + p.table + "_min-CP.csv", history_csv(p.conmin));
      if (drawn) {
        const std::string w = plot_constrained(*res.constrained, p, out / constrained_png_name(p));
        if (!w.empty()) warnings.push_back(w);
      }
    }
    top.write("constrained.json", constrained_json(*res.constrained).dump(2) + "\n");
  }
  if (res.sensitivity) {
    top.write("sensitivity.csv", sensitivity_csv(res.sensitivity->rows));
    if (s.figures) {
      const auto w = write_tornado_figures(res.sensitivity->rows, out);
      warnings.insert(warnings.end(), w.begin(), w.end());
    }
  }
  const auto tf = Clock::now();
  for (const auto& f : figures.finish()) warnings.push_back(f.png.filename().string() + ": " + f.message);
  const double drawing = std::chrono::duration<double>(Clock::now() - tf).count();
  res.plot_warnings = warnings;
  top.write("comparison.csv", csv);
  top.write("variants.csv", variants_csv(res));
  top.write("optimizations.json", optimizations.dump(2) + "\n");
  top.write("report.md", report_markdown(res, s));
  histories.commit();
  top.commit();
  const double total = std::chrono::duration<double>(Clock::now() - t0).count();
  res.timings.push_back({"writing (files, figure data and scripts)", total - drawing});
  res.timings.push_back({"figures (" + std::to_string(figures.images()) + " images, " +
                             std::to_string(figures.processes_used()) +
                             (figures.processes_used() == 1 ? " gnuplot process)" : " gnuplot processes)"),
                         drawing});
  return warnings;
}

}  // namespace propopt
