#include "propopt/studies/paper/report_md.hpp"

#include "propopt/common/number_text.hpp"
#include "propopt/common/output_text.hpp"
#include "propopt/studies/paper/report_sensitivity.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <sstream>

namespace propopt {
namespace {

using propopt_common::decimals;
using propopt_common::report_number;
using propopt_common::significant;
using propopt_common::signed_decimals;
using propopt_common::signed_significant;

std::string angles(const std::vector<double>& deg) {
  std::string s;
  for (double a : deg) s += (s.empty() ? "" : ", ") + report_number(a, decimals(2));
  return "(" + s + ")";
}

// " (n.b.)", " (flat)" or "": the summary table's mark of a row left out of the tallies.
std::string label_mark(const OptimizationRun& r) {
  if (r.significance.significant) return "";
  std::string mark;
  if (r.significance.flat) mark += " (flat)";
  if (r.significance.no_better_than_metal) mark += " (n.b.)";
  return mark.empty() ? " (n.s.)" : mark;
}

// " (11 of 361 grid points failed)" next to a number the failed points may have changed.
std::string failed_points_text(const Significance& g) {
  if (g.grid_failed == 0) return "";
  return " (" + std::to_string(g.grid_failed) + " of " + std::to_string(g.grid_failed + g.grid_points) +
         " grid points failed)";
}

// "5 of 25": the sweep points a Fig. 5 band row was computed without ("0 of 25" when none).
std::string band_left_out(const VariantResult& v, const ComparisonRow& row) {
  for (const auto& f : v.figure5)
    if (figure5_quantity(f.J) == row.quantity) {
      if (row.objective.find("metallic") != std::string::npos) return "-";
      const std::string text = std::to_string(f.failed) + " of " + std::to_string(f.points);
      return f.failed ? "**" + text + "**: the band is from " + std::to_string(f.points - f.failed) + " points" : text;
    }
  return "-";
}

void section_model(std::ostringstream& md, const ReproductionResult& res, const ReproduceSettings& s) {
  md << "## The model\n\n";
  for (const auto& v : res.variants)
    md << "- **" << v.name << "**: inflow model `" << v.inflow << "`; propeller " << v.propeller_summary << ".\n";
  md << "- Propeller proxy: the paper's propeller \"4102\" could not be identified; the blade is Navy propeller "
        "5868-9 of NACA TR 640 (Clark Y sections), see `reference/propeller-4102/README.md`. The absolute C_T, C_P "
        "and eta therefore differ from the paper's; the variant `calibrated` fits named settings of the proxy to the "
        "paper's metallic (initial) values only.\n";
  md << "- Optimizer: the project's C++ port of CONMIN, only the side constraints -90 <= theta <= 90, its own "
        "forward-difference gradients (NFDG = 0) and its own defaults";
  if (!to_json(res.settings).at("conmin_controls_set").empty())
    md << " except the controls set in the case file (" << to_json(res.settings).at("conmin_controls_set").dump() << ")";
  md << "; objective F = -C_T, C_P or -eta (the paper's \"minimize -C_T\") with the angles in "
     << angle_unit_name(res.settings.formulation.angle_unit) << ", objective scale "
     << report_number(res.settings.formulation.objective_scale) << "; every angle starts at ";
  if (res.settings.start_deg.empty() && res.settings.start_every_deg == kDefaultStartDeg)
    md << "0 deg (the middle of the bounds, the laminate without bending-twisting coupling).\n";
  else if (res.settings.start_deg.empty())
    md << report_number(res.settings.start_every_deg) << " deg (case file).\n";
  else
    md << angles(res.settings.start_deg) << " deg (case file).\n";
  md << "- Table 1 is run at beta75 = " << report_number(s.table1_beta75_deg) << " deg (see the inconsistencies below).\n";
  md << "- Every choice the paper leaves open is in `reference/ASSUMPTIONS.md` (sections on the coupled analysis "
        "and on the optimizations and the reproduction), each a named setting.\n\n";
}

// The headline: the paper's % change beside each variant's, and how the angles compare.
void section_summary(std::ostringstream& md, const ReproductionResult& res) {
  if (res.variants.empty() || res.variants.front().runs.empty()) return;
  md << "## Summary\n\n| table | objective | paper angles (deg) | paper % change |";
  for (const auto& v : res.variants) md << " " << v.name << " angles (deg) | " << v.name << " % change |";
  md << "\n|---|---|---|---|";
  for (std::size_t i = 0; i < res.variants.size(); ++i) md << "---|---|";
  md << "\n";
  const auto& first = res.variants.front().runs;
  for (std::size_t k = 0; k < first.size(); ++k) {
    const auto& spec = first[k].spec;
    const PaperRow& row = res.paper.optimization(spec.table, std::string(paper_name(spec.objective)));
    md << "| " << spec.table << " | " << paper_name(spec.objective) << " | " << angles(first[k].published_deg) << " | "
       << report_number(improvement_percent(spec.objective, row.initial.value_or(NAN), row.optimum.value_or(NAN)), decimals(2)) << " |";
    for (const auto& v : res.variants) {
      const auto& r = v.runs[k];
      const double init = objective_quantity(spec.objective, r.metal);
      md << " " << angles(r.conmin.optimum_deg) << " | "
         << report_number(improvement_percent(spec.objective, init, r.conmin.objective_quantity()), decimals(2)) << label_mark(r) << " |";
    }
    md << "\n";
  }
  md << "\n(% change: 100 (optimum - initial) / initial, positive = improvement, initial = the metallic blade; the "
        "paper's column is recomputed from its printed optimum and initial values. (n.b.) = no better than the metal "
        "blade, (flat) = a flat objective: see \"Flat objectives and optima no better than the metal blade\"; such rows "
        "are left out of the tallies and scores.)\n\n";
  for (const auto& v : res.variants) {
    int same_sign = 0, angles_compared = 0;
    std::string left_out;
    double sum_abs = 0.0;
    for (const auto& r : v.runs) {
      if (!r.significance.significant) {  // flat, or no better than the metal blade: not in any tally
        left_out += (left_out.empty() ? "" : ", ") + ("Table " + r.spec.table + " " + std::string(paper_name(r.spec.objective)) +
                                                     " (" + r.significance.label() + ")");
        continue;
      }
      for (std::size_t i = 0; i < r.published_deg.size() && i < r.conmin.optimum_deg.size(); ++i) {
        ++angles_compared;
        same_sign += (r.published_deg[i] < 0) == (r.conmin.optimum_deg[i] < 0) ? 1 : 0;
        sum_abs += std::abs(r.published_deg[i] - r.conmin.optimum_deg[i]);
      }
    }
    if (angles_compared == 0) continue;
    md << "- `" << v.name << "`: " << same_sign << " of " << angles_compared
       << " optimum angles have the paper's sign; mean |difference| " << report_number(sum_abs / angles_compared, decimals(1))
       << " deg" << (left_out.empty() ? "" : " (left out: " + left_out + ")")
       << "; " << v.runs.size() << " optimizations in " << report_number(v.seconds, decimals(2)) << " s (with the grids and "
       << "sweeps).\n";
  }
  md << "\n";
}

void section_calibration(std::ostringstream& md, const VariantResult& v) {
  if (!v.calibration) return;
  const auto& cal = *v.calibration;
  md << "## Calibration (variant `" << v.name << "`)\n\n";
  md << "Hypothesis: " << v.definition.hypothesis << ". Fitted to the paper's metallic values only (never to the "
        "optima), least squares on C/C_paper - 1 of the metal blade's C_T and C_P at the "
     << (cal.checks.size() == 2 ? std::string("two reference states")
                                : std::to_string(cal.checks.size()) + " reference states (C_T only where the paper gives no C_P)")
     << "; "
     << cal.fit.evaluations << " evaluations, " << cal.fit.message << ", sum of squares "
     << report_number(cal.fit.sum_of_squares_initial, significant(3)) << " -> " << report_number(cal.fit.sum_of_squares, significant(3)) << ".\n\n";
  md << "| setting | proxy | " << v.name << " |\n|---|---|---|\n";
  for (const auto& cv : cal.values) md << "| `" << cv.key << "` | " << report_number(cv.before) << " | " << report_number(cv.after, significant(5)) << " |\n";
  md << "\n| reference state | paper C_T | before the fit C_T | fitted C_T | paper C_P | before C_P | fitted C_P | "
        "fitted eta |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : cal.checks)
    md << "| " << c.target.label << " | " << report_number(c.target.CT) << " | " << report_number(c.before.CT) << " | " << report_number(c.after.CT)
       << " | " << (c.target.fit_CP ? report_number(c.target.CP) : std::string("-")) << " | " << report_number(c.before.CP) << " | "
       << report_number(c.after.CP) << " | " << report_number(c.after.eta) << " |\n";
  if (v.flexibility) {
    const auto& f = *v.flexibility;
    md << "\nThen `" << f.values[0].key << "` " << report_number(f.values[0].before) << " -> " << report_number(f.values[0].after, significant(5))
       << ", fitted to Fig. 5's composite C_T band (six band ends, " << f.fit.evaluations << " sweeps"
       << (f.fit.failed_evaluations ? ", " + std::to_string(f.fit.failed_evaluations) +
                                          " of them with a failed analysis (rejected trial values)"
                                    : std::string())
       << ", sum of squares "
       << report_number(f.fit.sum_of_squares_initial, significant(3)) << " -> " << report_number(f.fit.sum_of_squares, significant(3)) << ").\n";
  }
  md << "\nThe optimum angles and % changes are not fit targets; how far the fitted settings move them is in "
        "\"Identifiability\" below.\n\n";
}

// The variants ranked by their score on the Table 1-3 numbers they were not fitted to.
void section_variants(std::ostringstream& md, const ReproductionResult& res) {
  std::vector<VariantScore> scores;
  for (const auto& v : res.variants) scores.push_back(v.score);
  md << "## Variants ranked\n\nEach variant is one model hypothesis plus its calibration. It is scored on the Table "
        "1-3 numbers its fit targets do not determine (angles within 3 deg, modulo 180; values within 3 %), leaving "
        "out the rows labelled flat or no better than the metal blade (listed below). The % changes are in the summary above, side by side, not "
        "scored.\n\n| rank | variant | hypothesis | fitted to | within tolerance / scored |\n|---|---|---|---|---|\n";
  int rank = 0;
  for (const VariantScore* sc : rank_variants(scores)) {
    const VariantResult* v = nullptr;
    for (const auto& x : res.variants)
      if (x.name == sc->variant) v = &x;
    md << "| " << ++rank << " | `" << v->name << "` | " << v->definition.hypothesis << " | "
       << fit_targets_text(v->definition, res.paper) << " | " << sc->within << " / " << sc->total << " |\n";
  }
  md << "\nWithin tolerance, per variant:\n\n";
  for (const auto& v : res.variants) {
    std::string hits;
    for (const auto& n : v.score.numbers)
      if (n.scored && n.within) hits += (hits.empty() ? "" : "; ") + ("Table " + n.table + " " + n.objective + " " + n.quantity);
    const std::string left_out = left_out_text(v.score);
    md << "- `" << v.name << "`: " << (hits.empty() ? "none" : hits) << (left_out.empty() ? "" : "; left out: " + left_out)
       << "\n";
  }
  md << "\n";
}

// The flat-objective rule's two labels, for every optimization (significance.hpp).
void section_significance(std::ostringstream& md, const ReproductionResult& res, const ReproduceSettings& s) {
  md << "## Flat objectives and optima no better than the metal blade\n\nCONMIN cannot tell a change below its own "
        "stopping threshold for the run, max(DABFUN, DELFUN |F|) (DABFUN = 0.001 |F0| by default), from no progress. "
        "Two different things fall below it. **Flat**: the objective near the optimum varies by less than the "
        "threshold, measured on the landscape: at least "
     << report_number(100.0 * s.flat_fraction, decimals(0))
     << " % of its grid points are within the threshold of the best (`--flat-fraction`). **No better than the metal "
        "blade**: the optimum improves on the metal blade by less than the threshold (or is worse); the objective may "
        "have a sharp optimum. Rows with either label are left out of every tally and score. Grid points whose "
        "analysis failed are left out of the fraction and counted.\n\n"
        "| variant | table | objective | label | improvement over metal | threshold | grid points within the threshold "
        "of the best | failed grid points |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& v : res.variants)
    for (const auto& r : v.runs) {
      const auto& g = r.significance;
      md << "| `" << v.name << "` | " << r.spec.table << " | " << paper_name(r.spec.objective) << " | "
         << (g.significant ? g.label() : "**" + g.label() + "**") << " | " << report_number(g.improvement, significant(3)) << " | "
         << report_number(g.threshold, significant(3)) << " | " << g.within_threshold << " of " << g.grid_points << " ("
         << report_number(100.0 * g.fraction_within(), decimals(0)) << " %) | " << g.grid_failed << " |\n";
    }
  md << "\n";
}

// Which fitted setting moves the ply-angle effect, and what the metal values pin down.
void section_identifiability(std::ostringstream& md, const ReproductionResult& res) {
  md << "## Identifiability\n\nFor each calibrated variant: the change of each % change (optimum angles held) and of "
        "the fit residuals for one step of each fitted setting (5 % of a scale, 0.5 deg of the datum offset).\n\n";
  for (const auto& v : res.variants) {
    if (!v.probes || !v.identifiability) continue;
    const auto& p = *v.probes;
    const auto& id = *v.identifiability;
    md << "### `" << v.name << "`\n\n| quantity |";
    for (const auto& k : p.parameters) md << " per step of `" << k << "` |";
    md << "\n|---|";
    for (std::size_t k = 0; k < p.parameters.size(); ++k) md << "---|";
    md << "\n";
    for (std::size_t e = 0; e < p.effects.size(); ++e) {
      md << "| " << p.effects[e] << " (points) |";
      for (double d : p.effect_jacobian[e]) md << " " << report_number(d, signed_significant(3)) << " |";
      md << "\n";
    }
    std::vector<double> col(p.parameters.size(), 0.0);
    for (const auto& row : p.residual_jacobian)
      for (std::size_t k = 0; k < row.size(); ++k) col[k] += row[k] * row[k];
    md << "| fit residual norm change |";
    for (double c : col) md << " " << report_number(std::sqrt(c), significant(3)) << " |";
    md << "\n\nSingular values of the residual Jacobian:";
    for (double sv : id.singular_values) md << " " << report_number(sv, significant(3));
    md << ". The combination the metal values see least is";
    for (std::size_t k = 0; k < p.parameters.size(); ++k)
      md << (k ? ", " : " ") << report_number(id.weakest_direction[k], signed_decimals(2)) << " x `" << p.parameters[k] << "`";
    md << ".\n\n";
  }
  // Across the variants fitted to the metal values: same targets, different ply-angle effects.
  std::string rows;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& v : res.variants) {
    if (!v.calibration || v.flexibility) continue;
    for (const auto& r : v.runs)
      if (r.spec.table == "2" && r.spec.objective == Objective::max_CT) {
        const double gain = improvement_percent(r.spec.objective, objective_quantity(r.spec.objective, r.metal),
                                                r.conmin.objective_quantity());
        lo = std::min(lo, gain);
        hi = std::max(hi, gain);
        rows += "| `" + v.name + "` | " + report_number(v.calibration->fit.sum_of_squares, significant(3)) + " | " + report_number(gain, decimals(1)) + " |\n";
      }
  }
  if (!rows.empty()) {
    md << "Variants fitted to the same metal values:\n\n| variant | fit sum of squares | Table 2 max C_T % change |\n|---|---|---|\n"
       << rows << "\nIn plain words: the paper's metal values fix the level of C_T and C_P, and so a chord scale for each "
          "hypothesis, but not the blade's flexibility. Hypotheses that fit them about equally well give Table 2 max "
          "C_T gains from " << report_number(lo, decimals(1)) << " to " << report_number(hi, decimals(1)) << " %. The % changes therefore measure the "
          "hypothesis, not the paper's data; only a flexibility target (Fig. 5's composite band) or the paper's "
          "missing inputs (rpm, thickness, ply order, blade-angle datum) could pin them.\n\n";
  }
}

void table_rows(std::ostringstream& md, const VariantResult& v, const PaperTables& paper, const std::string& table) {
  bool any = false;
  for (const auto& r : v.runs) any = any || r.spec.table == table;
  if (!any) return;
  const bool two = table != "1";
  const OptimizationRun* first = nullptr;
  for (const auto& r : v.runs)
    if (r.spec.table == table) { first = &r; break; }
  md << "### Table " << table << " (" << first->spec.laminate << ", J = " << report_number(first->spec.op.J)
     << ", beta75 = " << report_number(first->spec.op.beta75_deg) << " deg), variant `" << v.name << "`\n\n";
  md << "| objective | theta1 paper | theta1 ours |" << (two ? " theta2 paper | theta2 ours |" : "")
     << " optimum paper | optimum ours | initial paper | initial ours (metal) | % change paper | % change ours | "
        "CONMIN iterations / analyses / stop |\n";
  md << "|---|---|---|" << (two ? "---|---|" : "") << "---|---|---|---|---|---|---|\n";
  for (const auto& r : v.runs) {
    if (r.spec.table != table) continue;
    const PaperRow& row = paper.optimization(table, std::string(paper_name(r.spec.objective)));
    const double ours = r.conmin.objective_quantity();
    const double init = objective_quantity(r.spec.objective, r.metal);
    md << "| " << paper_name(r.spec.objective) << " | " << report_number(row.theta1_deg.value_or(NAN)) << " | "
       << report_number(r.conmin.optimum_deg[0], decimals(2)) << " |";
    if (two) md << " " << report_number(row.theta2_deg.value_or(NAN)) << " | " << report_number(r.conmin.optimum_deg.at(1), decimals(2)) << " |";
    md << " " << report_number(row.optimum.value_or(NAN)) << " | " << report_number(ours) << " | " << report_number(row.initial.value_or(NAN))
       << " | " << report_number(init) << " | " << report_number(row.pct_change_printed.value_or(NAN)) << " | "
       << report_number(improvement_percent(r.spec.objective, init, ours), decimals(2)) << " | " << r.conmin.iterations << " / "
       << r.conmin.analyses << " / " << r.conmin.termination << " |\n";
  }
  md << "\n";
}

void section_is_it_optimal(std::ostringstream& md, const VariantResult& v, const ReproduceSettings& s) {
  md << "### Is the optimum the best one? (variant `" << v.name << "`)\n\n";
  md << "For each optimization: CONMIN's answer from its start; the best point of a " << s.oracle_points << " x "
     << s.oracle_points << " grid within " << report_number(s.oracle_radius_deg) << " deg of it (the local oracle); the best "
     << "point of the grid over the whole range (" << s.landscape_points << " x " << s.landscape_points
     << " points for two variables, " << s.line_points << " for one); CONMIN restarted from that grid point; and our "
        "model evaluated at the paper's published angles.\n\n";
  md << "| table | objective | CONMIN from start | best grid point near it | best of the whole grid | CONMIN from grid "
        "best | better optimum than CONMIN's? | our model at the published angles | published point an optimum of "
        "our model? |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : v.runs) {
    const Objective o = r.spec.objective;
    md << "| " << r.spec.table << " | " << paper_name(o) << " | " << angles(r.conmin.optimum_deg) << ": "
       << report_number(r.conmin.objective_quantity(), decimals(5)) << (r.conmin.analysis_failed ? " (analysis failed)" : "") << " | "
       << angles(r.grid_near.x_deg) << ": " << report_number(r.grid_near.quantity, decimals(5)) << " | " << angles(r.grid_global.x_deg)
       << ": " << report_number(r.grid_global.quantity, decimals(5)) << failed_points_text(r.significance) << " | ";
    if (r.from_grid_best)
      md << angles(r.from_grid_best->optimum_deg) << ": " << report_number(r.from_grid_best->objective_quantity(), decimals(5));
    else
      md << "not run";
    md << " | " << (r.better_optimum_exists ? "**yes**" : "no") << " | ";
    if (r.at_published) {
      const double at = objective_quantity(o, *r.at_published);
      const double shortfall = improvement_percent(o, at, r.best_quantity());  // how much better the best is
      md << angles(r.published_deg) << ": " << report_number(at, decimals(5)) << " | ";
      if (shortfall > 100.0 * s.better_tolerance)
        md << "**no**: " << report_number(shortfall, decimals(2)) << " % worse than the best";
      else
        md << "yes, within " << report_number(100.0 * s.better_tolerance) << " %";
    } else {
      md << "analysis failed | n/a";
    }
    md << " |\n";
  }
  md << "\nThe maps `" << (v.name == "proxy" ? "" : v.name + "/")
     << "landscape_<table>_<objective>.png` show each objective over the whole square with CONMIN's path from its "
        "start; a better optimum exists when the whole-grid search (and CONMIN restarted there) beats CONMIN's "
        "answer by more than "
     << report_number(100.0 * s.better_tolerance) << " %.\n\n";
}

void section_figure5(std::ostringstream& md, const ReproductionResult& res) {
  bool any = false;
  for (const auto& v : res.variants) any = any || !v.figure5.empty();
  if (!any) return;
  md << "## Fig. 5 statements (beta75 = 15 deg)\n\n| variant | statement | J | paper | ours | sweep points left out "
        "(diverged or not converged) |\n|---|---|---|---|---|---|\n";
  for (const auto& v : res.variants)
    for (const auto& row : v.comparison)
      if (row.table == "fig5")
        md << "| " << v.name << " | " << row.objective << " | " << row.quantity.substr(4) << " | " << report_number(row.published)
           << " | " << report_number(row.computed) << " | " << band_left_out(v, row) << " |\n";
  md << "\nThe figures `fig5_CT.png`, `fig6_CP.png`, `fig7_eta.png` (and `sweep.csv`) are the sweeps of [0/90/theta]s over "
        "-90..90 deg in 7.5 deg steps at J = 0.45, 0.5, 0.55 and beta75 = 15 and 25 deg.\n\n";
}

void section_inconsistencies(std::ostringstream& md, const PaperTables& paper, const ReproduceSettings& s) {
  md << "## The paper's own inconsistencies and what we assumed\n\n";
  double ct_055 = NAN;
  for (const PaperRow* row : paper.figure5())
    if (row->objective == "metallic C_T" && std::abs(row->J - 0.55) < 1e-9) ct_055 = row->initial.value_or(NAN);
  md << "- **Table 1's beta.** The text says J = 0.8 and beta75 = 15 deg, but Table 1's initial values "
     << "are Table 3's (J = 0.8, beta75 = 25 deg); at 15 deg the paper's own metallic C_T is already " << report_number(ct_055)
     << " at J = 0.55 (Fig. 5), so J = 0.8 would give hardly any thrust. We run Table 1 at beta75 = "
     << report_number(s.table1_beta75_deg) << " deg (setting `--table1-beta75`).\n";
  const PaperRow& t3 = paper.optimization("3", "max C_T");
  const double printed = t3.pct_change_printed.value_or(NAN);
  md << "- **Table 3's " << report_number(printed) << " %.** The printed change does not follow from " << report_number(*t3.optimum)
     << " / " << report_number(*t3.initial) << " (= "
     << report_number(improvement_percent(Objective::max_CT, *t3.initial, *t3.optimum), decimals(2)) << " %); an optimum of "
     << report_number(*t3.initial * (1.0 + printed / 100.0), decimals(5)) << " would give exactly " << report_number(printed)
     << " %, so a digit was probably misprinted. comparison.csv uses the printed optimum " << report_number(*t3.optimum)
     << " as published; the report's tables show the paper's printed % beside ours.\n";
  md << "- **The conclusion's wording.** \"Minimizing the coefficient of thrust\" and \"minimizing the coefficiency\" "
        "mean minimizing C_P and maximizing eta, as in the abstract and the tables; Table 1 prints \"Maximize n\" for "
        "eta and its 1.034 is a percent. We use the tables' objectives.\n";
  md << "- **Fig. 5's run count.** -90..90 in 7.5 deg steps is 25 values; the paper's 24 runs count -90 and +90 (the "
        "same laminate) once. Our sweep computes that laminate once and shows it at both ends.\n";
  md << "- Every note of `reference/paper-tables.csv`:\n\n";
  for (const auto& row : paper.rows)
    if (!row.notes.empty()) md << "  - table " << row.table << ", " << row.objective << ": " << row.notes << "\n";
  md << "\n";
}

}  // namespace

std::string report_markdown(const ReproductionResult& res, const ReproduceSettings& s) {
  propopt_common::OutputText md;
  md << "# Reproduction of Khan, Adams & Malik, Tables 1-3 and Figs. 5-7\n\n";
  md << "Made by `propopt reproduce` in " << report_number(res.seconds, decimals(2)) << " s on " << res.threads
     << " threads. Every number below comes from this run; the published numbers are read from "
        "`reference/paper-tables.csv`. `comparison.csv` has one row per published number and variant "
        "(difference = ours - paper).\n\n";
  section_summary(md, res);
  section_model(md, res, s);
  section_variants(md, res);
  section_significance(md, res, s);
  for (const auto& v : res.variants) section_calibration(md, v);
  section_identifiability(md, res);
  md << sensitivity_section(res.sensitivity, s.sensitivity_variant.value_or(""));
  md << "## Tables 1-3\n\n";
  for (const auto& v : res.variants)
    for (const std::string table : {"1", "2", "3"}) table_rows(md, v, res.paper, table);
  for (const auto& v : res.variants) section_is_it_optimal(md, v, s);
  if (res.constrained) section_constrained(md, *res.constrained);
  section_figure5(md, res);
  section_inconsistencies(md, res.paper, s);
  if (!res.plot_warnings.empty()) {
    md << "## Figures not made\n\n";
    for (const auto& w : res.plot_warnings) md << "- " << w << "\n";
    md << "\n";
  }
  return md.str();
}

}  // namespace propopt
