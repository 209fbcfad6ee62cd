// The outputs of the constrained study (constrained_study.hpp): constrained.json, the shaded maps
// and the report.md section.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <cstdio>
#include <sstream>

#include "propopt/common/number_text.hpp"
#include "propopt/common/output_text.hpp"
#include "propopt/formats/json_numbers.hpp"
#include "propopt/plot/plot.hpp"
#include "propopt/studies/optimize/constrained_study.hpp"
#include "propopt/studies/optimize/optimize_output.hpp"

namespace propopt {
namespace {

constexpr const char* kColours[] = {"#D55E00", "#0072B2", "#009E73", "#CC79A7"};

using propopt_common::decimals;
using propopt_common::plot_number;
using propopt_common::significant;
using propopt_common::signed_decimals;

// A number of the report's table: "NaN" where there is none, as in the maps' data.
std::string cell(double v, propopt_common::NumberFormat f) { return propopt_common::formatted_or(v, f, "NaN"); }

std::string angles(const std::vector<double>& x) {
  std::string s;
  for (double a : x) s += (s.empty() ? "" : ", ") + cell(a, decimals(2));
  return s;
}

std::string point_title(const ConstrainedPoint& p) {
  return "Table " + p.table + " operating point (J " + cell(p.op.J, significant(6)) + ", beta75 " +
         cell(p.op.beta75_deg, significant(6)) + " deg)";
}

std::string active_text(const PlyOptimizationResult& r) {
  std::string s;
  for (int k : r.active) s += (s.empty() ? "" : ", ") + std::string("g") + std::to_string(k + 1);
  for (int b : r.active_side) s += (s.empty() ? "" : ", ") + std::string(b < 0 ? "lower" : "upper") + " bound of theta" + std::to_string(std::abs(b));
  return s.empty() ? "none" : s;
}

}  // namespace

std::string constrained_png_name(const ConstrainedPoint& p) { return "landscape_constrained_" + p.table + "_min-CP.png"; }

nlohmann::json constrained_json(const ConstrainedStudy& study) {
  nlohmann::json j;
  j["variant"] = study.variant;
  j["study_file"] = study.spec.file.filename().string();
  j["objective"] = std::string(cli_name(study.spec.objective));
  j["laminate"] = study.spec.laminate;
  j["material_added"] = study.spec.material;
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : study.points) {
    const OptimizationContext ctx{study.spec.laminate, p.op, p.metal, OptimizationSettings{}};  // "settings" erased below
    nlohmann::json run = result_json(p.conmin, ctx);
    run.erase("settings");
    run["table"] = p.table;
    run["grid_points_per_axis"] = p.axis.size();
    run["grid_feasible_points"] = p.feasible_points;
    if (p.best_feasible)
      run["best_feasible_grid_point"] = {{"x_deg", p.best_feasible->x_deg}, {"value", p.best_feasible->quantity}};
    points.push_back(run);
  }
  j["operating_points"] = points;
  return j;
}

std::string plot_constrained(const ConstrainedStudy& study, const ConstrainedPoint& p, const std::filesystem::path& png) {
  const std::size_t n = p.axis.size();
  const std::size_t m = p.conmin.constraints.size();
  propopt_common::OutputText f;
  std::vector<propopt_common::OutputText> g(m);
  for (std::size_t jy = 0; jy < n; ++jy) {
    for (std::size_t ix = 0; ix < n; ++ix) {
      const std::size_t k = jy * n + ix;
      const std::string xy = plot_number(p.axis[ix]) + ' ' + plot_number(p.axis[jy]) + ' ';
      f << xy << (p.failed[k] ? "NaN" : plot_number(objective_quantity(study.spec.objective, p.grid[k].coefficients))) << '\n';
      for (std::size_t c = 0; c < m; ++c) g[c] << xy << (p.failed[k] ? "NaN" : plot_number(p.grid[k].g[c])) << '\n';
    }
    f << '\n';
    for (auto& s : g) s << '\n';
  }
  propopt_common::OutputText path;
  for (const auto& x : p.conmin.path_deg) path << plot_number(x[0]) << ' ' << plot_number(x[1]) << '\n';
  path << "\n\n";
  if (p.best_feasible) path << plot_number(p.best_feasible->x_deg[0]) << ' ' << plot_number(p.best_feasible->x_deg[1]) << '\n';
  else path << "NaN NaN\n";
  const std::string stem = png.stem().string();
  std::vector<plot::DataFile> data{{stem + "_f.dat", f.str()}, {stem + "_path.dat", path.str()}};
  for (std::size_t c = 0; c < m; ++c) data.push_back({stem + "_g" + std::to_string(c + 1) + ".dat", g[c].str()});

  propopt_common::OutputText s;
  // g = 0 lines into tables (contours are drawn only by splot), then one 2-D plot: the C_P map,
  // each constraint's infeasible side shaded (rgbalpha, transparent where g <= 0), the lines,
  // CONMIN's path and the best feasible grid point.
  s << "set contour base\nunset surface\nset view map\nset cntrparam levels discrete 0\n";
  for (std::size_t c = 0; c < m; ++c)
    s << "set table " << plot::quoted(stem + "_g" + std::to_string(c + 1) + "_zero.tab") << "\nsplot "
      << plot::quoted(stem + "_g" + std::to_string(c + 1) + ".dat") << " using 1:2:3 with lines\nunset table\n";
  s << "unset contour\nset surface\n"
    << "set title "
    << plot::quoted("min " + std::string(quantity_name(study.spec.objective)) + " subject to the design constraints, " +
                    point_title(p) + " (" + study.variant + ")")
    << "\nset xlabel 'theta1 (deg)'\nset ylabel 'theta2 (deg)'\nset cblabel "
    << plot::quoted(std::string(quantity_name(study.spec.objective))) << "\n"
    << "set xrange [-90:90]\nset yrange [-90:90]\nset size ratio -1\n"
    << "set key outside below horizontal samplen 3 spacing 1.1 width 1\nset palette rgb 33,13,10\n";
  std::vector<std::string> items;
  const std::string path_dat = plot::quoted(stem + "_path.dat");
  items.push_back(plot::quoted(stem + "_f.dat") + " using 1:2:3 with image notitle");
  for (std::size_t c = 0; c < m; ++c) {
    const std::string col = kColours[c % std::size(kColours)];
    const int r = std::stoi(col.substr(1, 2), nullptr, 16), gg = std::stoi(col.substr(3, 2), nullptr, 16),
              b = std::stoi(col.substr(5, 2), nullptr, 16);
    items.push_back(plot::quoted(stem + "_g" + std::to_string(c + 1) + ".dat") + " using 1:2:(" + std::to_string(r) + "):(" +
                    std::to_string(gg) + "):(" + std::to_string(b) + "):($3 > 0 ? 150 : 0) with rgbalpha notitle");
    items.push_back("keyentry with boxes fs transparent solid 0.6 noborder fc rgb '" + col + "' title " +
                    plot::quoted("g" + std::to_string(c + 1) + " > 0: " + p.conmin.constraints[c].name() + " violated"));
    items.push_back(plot::quoted(stem + "_g" + std::to_string(c + 1) + "_zero.tab") + " using 1:2 with lines lw 2.5 lc rgb '" + col +
                    "' title 'g" + std::to_string(c + 1) + " = 0'");
  }
  items.push_back(path_dat + " index 0 using 1:2 with linespoints pt 7 ps 1.2 lw 2 lc rgb 'black' title 'CONMIN path'");
  items.push_back(path_dat + " index 1 using 1:2 with points pt 4 ps 2.5 lw 2 lc rgb 'white' title 'best feasible grid point'");
  s << "plot ";
  for (std::size_t k = 0; k < items.size(); ++k) s << (k ? ", \\\n     " : "") << items[k];
  s << "\n";
  // The g = 0 tables are gnuplot's intermediate output; the script remakes them when it is run again.
  std::vector<std::string> tables;
  for (std::size_t c = 0; c < m; ++c) tables.push_back(stem + "_g" + std::to_string(c + 1) + "_zero.tab");
  const plot::Result r = plot::render_script(s.str(), data, png, 900, 900, tables);
  return r.failed() ? png.filename().string() + ": " + r.message : std::string();
}

void section_constrained(std::ostringstream& md, const ConstrainedStudy& study) {
  md << "## Constrained designs: minimum power at equal thrust and a Tsai-Wu limit\n\n";
  md << "The paper's problems have side constraints only. Here CONMIN's method of feasible directions minimizes C_P of "
     << study.spec.laminate << " (" << study.variant << ") subject to ";
  for (std::size_t c = 0; c < study.spec.constraints.size(); ++c)
    md << (c ? " and " : "") << "g" << c + 1 << ": " << study.spec.constraints[c].name();
  md << ", at the paper's two operating points, from the default start (0, 0) with finite-difference gradients. "
        "CONMIN sees g <= 0 (g1 = 1 - C_T / C_T,metal, g2 = 1.5 FI - 1, FI the largest Tsai-Wu index of any ply face at "
        "any Gauss point under the converged aerodynamic load plus the centrifugal load); a constraint is active when "
        "g >= CT (-0.1 at the start, shrinking to -CTMIN = -0.004) and violated when g > CTMIN. Ply strengths and density "
        "are those of `reference/"
     << study.spec.file.filename().string()
     << "` (T300/5208; the paper gives none). The grid is the oracle: the best grid point with every g <= 0. "
        "`constrained.json` has every number, `landscape_constrained_<table>_min-CP.png` the maps with the infeasible "
        "regions shaded.\n\n";
  md << "| operating point | metal C_T, C_P | optimum theta1, theta2 (deg) | C_P | % change | C_T (% vs metal) | Tsai-Wu FI | "
        "g at the optimum | active set at the optimum | iterations with a feasible direction | best feasible grid point | "
        "Tsai-Wu FI over the grid | termination |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& p : study.points) {
    const auto& r = p.conmin;
    const auto& d = r.design_at_optimum;
    std::string g;
    for (double v : d.g) g += (g.empty() ? "" : ", ") + cell(v, decimals(4));
    int feasible_dirs = 0;
    for (const auto& it : r.iterations_log) feasible_dirs += it.direction == "feasible";
    md << "| " << point_title(p) << " | " << cell(p.metal.CT, decimals(5)) << ", " << cell(p.metal.CP, decimals(5)) << " | "
       << angles(r.optimum_deg) << " | " << cell(r.at_optimum.CP, decimals(5)) << " | "
       << cell(improvement_percent(study.spec.objective, p.metal.CP, r.at_optimum.CP), decimals(2)) << " | "
       << cell(r.at_optimum.CT, decimals(5)) << " (" << cell(100.0 * (r.at_optimum.CT - p.metal.CT) / p.metal.CT, signed_decimals(2)) << ") | "
       << cell(d.responses.tsai_wu, decimals(4)) << " | " << g << " | "
       << active_text(r) << " | " << feasible_dirs << " of " << r.iterations_log.size() << " | ";
    if (p.best_feasible)
      md << "(" << angles(p.best_feasible->x_deg) << "), C_P " << cell(p.best_feasible->quantity, decimals(5)) << ", "
         << p.feasible_points << " of " << p.axis.size() * p.axis.size() << " points feasible";
    else
      md << "no feasible grid point";
    double fi_lo = INFINITY, fi_hi = -INFINITY;
    for (std::size_t k = 0; k < p.grid.size(); ++k)
      if (!p.failed[k]) fi_lo = std::min(fi_lo, p.grid[k].responses.tsai_wu), fi_hi = std::max(fi_hi, p.grid[k].responses.tsai_wu);
    md << " | " << cell(fi_lo, decimals(4)) << " to " << cell(fi_hi, decimals(4)) << " | " << r.termination << " |\n";
  }
  md << "\nC_T and C_P of this blade ride on the same elastic twist, so at the thrust bound their gradients are "
        "nearly parallel and CONMIN's feasible-direction sub-problem finds little or no usable direction (its margin BETA, "
        "listed below, is near zero): the steps along the bound are tiny or none. CONMIN accepts 0 < g <= CTMIN = 0.004, i.e. up to 0.4 % "
        "less thrust than the metal blade; a C_P reduction of that size is the tolerance, not a gain. The best feasible "
        "grid point is the check.\n";
  md << "\nPer iteration (the active constraints CONMIN used for the direction, 1-based; `-` none):\n\n";
  for (const auto& p : study.points) {
    md << "- " << point_title(p) << ":";
    for (const auto& it : p.conmin.iterations_log) {
      std::string a;
      for (int k : it.active) a += (a.empty() ? "" : "+") + std::string("g") + std::to_string(k);
      md << " " << it.iter << " " << (a.empty() ? "-" : a) << " (" << it.direction
         << (it.direction == "feasible" ? ", BETA " + cell(it.beta, significant(2)) : std::string()) << ");";
    }
    md << "\n";
  }
  md << "\n";
}

}  // namespace propopt
