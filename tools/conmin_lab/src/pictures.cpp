#include "conmin_lab/pictures.hpp"

#include <algorithm>
#include <cmath>
#include <conmin/verdict.hpp>
#include <cstdio>
#include <sstream>

#include "propopt/common/number_text.hpp"
#include "propopt/common/output_text.hpp"
#include "propopt/plot/plot.hpp"

namespace propopt {

namespace {

// Colours of the constraints' lines and shading (colour-blind safe, Okabe-Ito).
constexpr const char* kConstraintColours[] = {"#D55E00", "#0072B2", "#009E73", "#CC79A7", "#E69F00", "#56B4E9"};

using propopt_common::plot_number;

std::string colour(std::size_t j) { return kConstraintColours[j % std::size(kConstraintColours)]; }

struct Box {
  double x0, x1, y0, y1;
};

// The region the run visited (iterates and trial points) and the known optimum, padded by 8 % on
// each side.
Box visited_box(const ConminProblem& p, const std::vector<IterationView>& views) {
  Box b{INFINITY, -INFINITY, INFINITY, -INFINITY};
  auto add = [&](const std::vector<double>& x) {
    if (x.size() < 2 || !std::isfinite(x[0]) || !std::isfinite(x[1])) return;
    b.x0 = std::min(b.x0, x[0]), b.x1 = std::max(b.x1, x[0]);
    b.y0 = std::min(b.y0, x[1]), b.y1 = std::max(b.y1, x[1]);
  };
  for (const auto& v : views) {
    add(v.x);
    for (const auto& t : v.trials) add(t.x);
  }
  add(p.known_optimum);
  auto pad = [](double& lo, double& hi) {
    const double w = hi - lo;
    const double margin = w > 0 ? 0.08 * w : std::max(0.5, 0.1 * std::abs(lo));
    lo -= margin, hi += margin;
  };
  pad(b.x0, b.x1);
  pad(b.y0, b.y1);
  return b;
}

// Objective contour levels at quantiles of the sampled values, denser near the low end, so that
// both a narrow valley and the far slopes get lines.
std::vector<double> contour_levels(std::vector<double> f, int count) {
  f.erase(std::remove_if(f.begin(), f.end(), [](double v) { return !std::isfinite(v); }), f.end());
  std::sort(f.begin(), f.end());
  std::vector<double> levels;
  if (f.empty()) return levels;
  for (int k = 1; k <= count; ++k) {
    const double q = std::pow(static_cast<double>(k) / (count + 1), 2.0);
    const double v = f[static_cast<std::size_t>(q * static_cast<double>(f.size() - 1))];
    if (levels.empty() || v > levels.back() * (1 + 1e-12) + 1e-300) levels.push_back(v);
  }
  return levels;
}

// Shading of a constraint's infeasible side (g > 0) on an n x n grid, as the alpha of each cell:
// strong next to the g = 0 line, fading over `band` cells to a faint tint beyond (the textbook
// hatching along a constraint: it shows which side is infeasible in the constraint's own colour
// even where several infeasible sides overlap).
std::vector<int> infeasible_alpha(const std::vector<double>& g, int n, int band) {
  std::vector<int> alpha(g.size(), 0);
  for (int jy = 0; jy < n; ++jy)
    for (int ix = 0; ix < n; ++ix) {
      if (!(g[jy * n + ix] > 0)) continue;
      double d = band + 1.0;  // distance in cells to the nearest feasible cell, up to the band
      for (int dy = -band; dy <= band; ++dy)
        for (int dx = -band; dx <= band; ++dx) {
          const int y = jy + dy, x = ix + dx;
          if (y >= 0 && y < n && x >= 0 && x < n && g[y * n + x] <= 0) d = std::min(d, std::hypot(dx, dy));
        }
      alpha[jy * n + ix] = d > band ? 24 : static_cast<int>(std::lround(24 + 96 * (1 - (d - 1) / band)));
    }
  return alpha;
}

// Where each contour level crosses the vertical line at 85 % of the width (else the horizontal
// line at 85 % of the height): the spot for its label, so that the labels stand in one column.
std::vector<std::pair<double, double>> level_label_spots(const std::vector<double>& f, int n, const Box& b,
                                                         const std::vector<double>& levels) {
  std::vector<std::pair<double, double>> spots;
  const int col = static_cast<int>(0.85 * (n - 1)), row = static_cast<int>(0.85 * (n - 1));
  auto x_at = [&](int ix) { return b.x0 + (b.x1 - b.x0) * ix / (n - 1); };
  auto y_at = [&](int jy) { return b.y0 + (b.y1 - b.y0) * jy / (n - 1); };
  for (const double level : levels) {
    bool found = false;
    for (int jy = 0; jy + 1 < n && !found; ++jy) {
      const double a = f[jy * n + col] - level, c = f[(jy + 1) * n + col] - level;
      if (std::isfinite(a) && std::isfinite(c) && a * c <= 0 && a != c)
        spots.push_back({x_at(col), y_at(jy) + (y_at(jy + 1) - y_at(jy)) * a / (a - c)}), found = true;
    }
    for (int ix = 0; ix + 1 < n && !found; ++ix) {
      const double a = f[row * n + ix] - level, c = f[row * n + ix + 1] - level;
      if (std::isfinite(a) && std::isfinite(c) && a * c <= 0 && a != c)
        spots.push_back({x_at(ix) + (x_at(ix + 1) - x_at(ix)) * a / (a - c), y_at(row)}), found = true;
    }
    if (!found) spots.push_back({NAN, NAN});
  }
  // A label closer than 7 % of the frame to one kept before it is dropped (crowded levels).
  for (std::size_t k = 0; k < spots.size(); ++k)
    for (std::size_t q = 0; q < k && std::isfinite(spots[k].first); ++q)
      if (std::isfinite(spots[q].first) && std::hypot((spots[k].first - spots[q].first) / (b.x1 - b.x0),
                                                      (spots[k].second - spots[q].second) / (b.y1 - b.y0)) < 0.07)
        spots[k] = {NAN, NAN};
  return spots;
}

// A contour level or a bound in a key: 3 significant digits.
std::string level_text(double v) { return propopt_common::formatted(v, propopt_common::significant(3)); }

// Equal scales on both axes when the variables share a unit ("unit" of the file; none given
// counts as the same) and their ranges are within a factor 5 of each other (else one axis would
// be a sliver): a unit circle is then drawn round.
bool equal_aspect(const ConminProblem& p, const Box& b) {
  const bool same_unit = p.variable_units.size() < 2 || p.variable_units[0] == p.variable_units[1];
  const double wx = b.x1 - b.x0, wy = b.y1 - b.y0;
  return same_unit && wx > 0 && wy > 0 && std::max(wx, wy) <= 5.0 * std::min(wx, wy);
}

// The box widened about its centre along its shorter side to a square: with equal scales the
// picture then fills its frame (and shows more of the landscape around the path).
Box squared(Box b) {
  const double w = std::max(b.x1 - b.x0, b.y1 - b.y0);
  const double cx = 0.5 * (b.x0 + b.x1), cy = 0.5 * (b.y0 + b.y1);
  return {cx - 0.5 * w, cx + 0.5 * w, cy - 0.5 * w, cy + 0.5 * w};
}

// Where two or more infeasible sides overlap: a grey layer of its own (and its own key entry), so
// that the blend of two tints is a colour the key explains.
std::string overlap_grid(const std::vector<std::vector<double>>& g, int n, const Box& b, bool& any) {
  propopt_common::OutputText out;
  any = false;
  for (int jy = 0; jy < n; ++jy) {
    const double y = b.y0 + (b.y1 - b.y0) * jy / (n - 1);
    for (int ix = 0; ix < n; ++ix) {
      const double x = b.x0 + (b.x1 - b.x0) * ix / (n - 1);
      int violated = 0;
      for (const auto& gj : g) violated += gj[jy * n + ix] > 0 ? 1 : 0;
      any = any || violated >= 2;
      out << plot_number(x) << ' ' << plot_number(y) << ' ' << (violated >= 2 ? 70 : 0) << '\n';
    }
    out << '\n';
  }
  return out.str();
}

void draw_path(const ConminProblem& p, const std::vector<IterationView>& views, const std::filesystem::path& dir) {
  const bool equal_scales = equal_aspect(p, visited_box(p, views));
  const Box b = equal_scales ? squared(visited_box(p, views)) : visited_box(p, views);
  const int n = 121;
  const std::size_t m = p.ncon();
  propopt_common::OutputText fgrid;
  std::vector<double> fvalues;
  std::vector<std::vector<double>> gvalues(m);
  for (int jy = 0; jy < n; ++jy) {
    const double y = b.y0 + (b.y1 - b.y0) * jy / (n - 1);
    for (int ix = 0; ix < n; ++ix) {
      const double x = b.x0 + (b.x1 - b.x0) * ix / (n - 1);
      const auto e = p.evaluate(std::vector<double>{x, y});
      fgrid << plot_number(x) << ' ' << plot_number(y) << ' ' << plot_number(e.obj) << '\n';
      fvalues.push_back(e.obj);
      for (std::size_t j = 0; j < m; ++j) gvalues[j].push_back(e.g[j]);
    }
    fgrid << '\n';
  }
  // Each constraint's grid with its shading alpha; which constraints show a side and a line here.
  std::vector<propopt_common::OutputText> ggrid(m);
  std::vector<bool> shaded(m, false), crossed(m, false);
  for (std::size_t j = 0; j < m; ++j) {
    const auto alpha = infeasible_alpha(gvalues[j], n, 6);
    bool feasible_somewhere = false;
    for (int jy = 0; jy < n; ++jy) {
      const double y = b.y0 + (b.y1 - b.y0) * jy / (n - 1);
      for (int ix = 0; ix < n; ++ix) {
        const double x = b.x0 + (b.x1 - b.x0) * ix / (n - 1), g = gvalues[j][jy * n + ix];
        ggrid[j] << plot_number(x) << ' ' << plot_number(y) << ' ' << plot_number(g) << ' ' << alpha[jy * n + ix] << '\n';
        shaded[j] = shaded[j] || g > 0;
        feasible_somewhere = feasible_somewhere || g <= 0;
      }
      ggrid[j] << '\n';
    }
    crossed[j] = shaded[j] && feasible_somewhere;
  }
  // Iterates (index 0), trial points (index 1), start and end.
  propopt_common::OutputText path;
  for (const auto& v : views) path << plot_number(v.x[0]) << ' ' << plot_number(v.x[1]) << ' ' << v.iter << '\n';
  path << "\n\n";
  bool trials = false;
  for (const auto& v : views)
    for (const auto& t : v.trials) path << plot_number(t.x[0]) << ' ' << plot_number(t.x[1]) << '\n', trials = true;
  if (!trials) path << "NaN NaN\n";
  // Start (index 2) and end (index 3) as markers with legend entries (text labels would sit on the path).
  path << "\n\n" << plot_number(views.front().x[0]) << ' ' << plot_number(views.front().x[1]) << "\n\n\n"
       << plot_number(views.back().x[0]) << ' ' << plot_number(views.back().x[1]) << '\n';
  std::vector<plot::DataFile> data{{"path_f.dat", fgrid.str()}, {"path_iterates.dat", path.str()}};
  for (std::size_t j = 0; j < m; ++j) data.push_back({"path_g" + std::to_string(j + 1) + ".dat", ggrid[j].str()});

  propopt_common::OutputText s;
  const auto levels = contour_levels(fvalues, 14);
  // Contour lines into tables first (gnuplot draws contours only in splot), then one 2-D plot.
  s << "set contour base\nunset surface\nset view map\nset cntrparam levels discrete ";
  for (std::size_t k = 0; k < levels.size(); ++k) s << (k ? "," : "") << plot_number(levels[k]);
  s << "\nset table 'path_f_contours.tab'\nsplot 'path_f.dat' using 1:2:3 with lines\nunset table\n"
    << "set cntrparam levels discrete 0\n";
  for (std::size_t j = 0; j < m; ++j)
    s << "set table 'path_g" << j + 1 << "_zero.tab'\nsplot 'path_g" << j + 1 << ".dat' using 1:2:3 with lines\nunset table\n";
  // The levels' values beside their lines (one column of labels, see level_label_spots).
  const auto spots = level_label_spots(fvalues, n, b, levels);
  for (std::size_t k = 0; k < levels.size(); ++k)
    if (std::isfinite(spots[k].first))
      s << "set label " << k + 1 << " " << plot::quoted(level_text(levels[k])) << " at " << plot_number(spots[k].first) << ","
        << plot_number(spots[k].second) << " front center font ',8' textcolor rgb '#555555' boxed\n";
  s << "set style textbox opaque noborder fillcolor rgb 'white'\n";
  if (equal_scales) s << "set size ratio -1\n";
  s << "unset contour\nset surface\n"
    << "set title " << plot::quoted("CONMIN's path: " + p.name) << "\n"
    << "set xlabel " << plot::quoted(p.variable_names[0]) << "\nset ylabel " << plot::quoted(p.variable_names[1]) << "\n"
    << "set xrange [" << plot_number(b.x0) << ":" << plot_number(b.x1) << "]\nset yrange [" << plot_number(b.y0) << ":" << plot_number(b.y1) << "]\n"
    << "set key outside below center horizontal samplen 4 spacing 1.1 width 1 height 1\nset grid lc rgb '#dddddd'\n";
  // The infeasible side of each constraint, shaded where g > 0 (the rgbalpha image is transparent elsewhere).
  std::vector<std::string> items;
  for (std::size_t j = 0; j < m; ++j) {
    const auto c = colour(j);
    const int r = std::stoi(c.substr(1, 2), nullptr, 16), g = std::stoi(c.substr(3, 2), nullptr, 16),
              bl = std::stoi(c.substr(5, 2), nullptr, 16);
    // Key entries only for what the picture shows: a constraint satisfied over the whole region
    // has neither a shaded side nor a line here.
    if (!shaded[j]) continue;
    const std::string gj = "g" + std::to_string(j + 1);
    const std::string name = conmin::constraint_label(static_cast<int>(j), p.constraint_names);
    items.push_back("'path_" + gj + ".dat' using 1:2:(" + std::to_string(r) + "):(" + std::to_string(g) + "):(" +
                    std::to_string(bl) + "):4 with rgbalpha notitle");
    items.push_back("keyentry with boxes fs transparent solid 0.45 noborder fc rgb '" + c + "' title " +
                    plot::quoted(name + (crossed[j] ? " > 0 (infeasible side)" : " > 0 everywhere shown")));
    if (crossed[j])
      items.push_back("'path_" + gj + "_zero.tab' using 1:2 with lines lw 3 lc rgb '" + c + "' title " +
                      plot::quoted(gj + " = 0"));
  }
  bool overlap = false;
  data.push_back({"path_overlap.dat", overlap_grid(gvalues, n, b, overlap)});
  if (overlap) {
    items.push_back("'path_overlap.dat' using 1:2:(85):(85):(85):3 with rgbalpha notitle");
    items.push_back("keyentry with boxes fs transparent solid 0.45 noborder fc rgb '#555555' title "
                    "'two or more g > 0 (infeasible sides overlap)'");
  }
  items.push_back("'path_f_contours.tab' using 1:2 with lines lw 1 lc rgb '#888888' title 'f contours'");
  if (p.has_side_constraints) {
    bool any = false;
    for (std::size_t i = 0; i < 2; ++i)
      for (const double bound : {p.lower[i], p.upper[i]}) {
        const bool in = i == 0 ? bound > b.x0 && bound < b.x1 : bound > b.y0 && bound < b.y1;
        if (!in) continue;
        any = true;
        if (i == 0)
          s << "set arrow from " << plot_number(bound) << "," << plot_number(b.y0) << " to " << plot_number(bound) << "," << plot_number(b.y1)
            << " nohead dt 2 lw 2 lc rgb 'black'\n";
        else
          s << "set arrow from " << plot_number(b.x0) << "," << plot_number(bound) << " to " << plot_number(b.x1) << "," << plot_number(bound)
            << " nohead dt 2 lw 2 lc rgb 'black'\n";
      }
    if (any) items.push_back("keyentry with lines dt 2 lw 2 lc rgb 'black' title 'bounds'");
  }
  items.push_back("'path_iterates.dat' index 1 using 1:2 with points pt 6 ps 0.9 lc rgb '#7b3294' title 'line-search trials'");
  items.push_back("'path_iterates.dat' index 0 using 1:2 with linespoints pt 7 ps 1.2 lw 2 lc rgb 'black' title 'iterates'");
  // Start and end in black with their own shapes (a coloured marker vanishes on a shading of its colour).
  items.push_back("'path_iterates.dat' index 2 using 1:2 with points pt 4 ps 2.4 lw 2.5 lc rgb 'black' title 'start'");
  items.push_back("'path_iterates.dat' index 3 using 1:2 with points pt 6 ps 3 lw 2.5 lc rgb 'black' title 'end'");
  if (p.known_optimum.size() == 2) {  // the file's known answer, for comparison with CONMIN's end
    data.push_back({"path_known.dat", plot_number(p.known_optimum[0]) + ' ' + plot_number(p.known_optimum[1]) + '\n'});
    items.push_back("'path_known.dat' using 1:2 with points pt 3 ps 3 lw 2.5 lc rgb '#009E73' title " +
                    plot::quoted("known optimum" + (p.known_optimum_f ? " (f = " + level_text(*p.known_optimum_f) + ")"
                                                                      : std::string())));
  }
  s << "plot ";
  for (std::size_t k = 0; k < items.size(); ++k) s << (k ? ", \\\n     " : "") << items[k];
  s << "\n";
  // A long key (several constraints) gets its own height below the frame.
  const int key_rows = static_cast<int>(items.size()) / 2;
  plot::render_script(s.str(), data, dir / "path.png", 900, 800 + 22 * std::max(0, key_rows - 4));
}

// A log axis for f when every f is positive and they span more than two decades (a linear axis
// flattens the last iterations of a converging run), a linear one otherwise.
bool log_objective_axis(const std::vector<IterationView>& views) {
  double lo = INFINITY, hi = 0;
  for (const auto& v : views) {
    if (!std::isfinite(v.f)) continue;
    if (v.f <= 0) return false;
    lo = std::min(lo, v.f), hi = std::max(hi, v.f);
  }
  return hi > 0 && hi > 100.0 * lo;
}

// The violation panel: linear when CTMIN is visible against the largest violation (within a
// factor 100), else logarithmic with a violation of 0 drawn at the floor CTMIN / 100.
void violation_panel(std::ostringstream& s, double top, double ctmin, double feasibility) {
  const bool log_axis = top > 100.0 * ctmin;
  const double floor = ctmin / 100.0;
  s << "set xlabel 'iteration'\n"
    << "set key outside below center horizontal samplen 4 width 1 height 1\nset offsets 0, 0, 0, 0\n";
  if (log_axis)
    s << "set logscale y\nset format y '%g'\nset ylabel " << plot::quoted("largest violation (log; 0 drawn at " +
                                                                         level_text(floor) + ")")
      << "\nset yrange [" << plot_number(floor / 2) << ":" << plot_number(2 * top) << "]\n";
  else
    s << "unset logscale y\nset ylabel 'largest violation max(0, g_j)'\nset yrange [0:" << plot_number(1.12 * top) << "]\n";
  s << "plot 'convergence.dat' using 1:(" << (log_axis ? "$3 > " + plot_number(floor) + " ? $3 : " + plot_number(floor) : std::string("$3"))
    << ") with linespoints pt 5 lw 2 lc rgb '#D55E00' title 'largest violation', ";
  if (feasibility == ctmin)
    s << plot_number(ctmin) << " with lines dt 2 lw 2 lc rgb '#555555' title "
      << plot::quoted("CTMIN = " + level_text(ctmin) + " (CONMIN and the verdict tolerate up to it)") << "\n";
  else
    s << plot_number(ctmin) << " with lines dt 2 lw 2 lc rgb '#555555' title 'CTMIN (CONMIN tolerates)', " << plot_number(feasibility)
      << " with lines dt 3 lw 2 lc rgb '#0072B2' title 'verdict tolerance'\n";
}

void draw_convergence(const ConminProblem& p, const std::vector<IterationView>& views, const std::filesystem::path& dir,
                      double ctmin, double feasibility) {
  propopt_common::OutputText d;
  double top = std::max(ctmin, feasibility);  // the violation axis shows the tolerance lines
  for (const auto& v : views) {
    const double viol = largest_violation(v.g);
    d << v.iter << ' ' << plot_number(v.f) << ' ' << plot_number(viol) << '\n';
    if (std::isfinite(viol)) top = std::max(top, viol);
  }
  propopt_common::OutputText s;
  const bool constrained = p.ncon() > 0;
  const bool log_f = log_objective_axis(views);
  // The objective panel has a key only for a known optimum; the violation panel's key goes below
  // it, clear of both panels' curves.
  s << "set multiplot layout " << (constrained ? 2 : 1) << ",1 title " << plot::quoted("Convergence: " + p.name) << "\n"
    << "set grid lc rgb '#dddddd'\nunset key\nset lmargin 12\nset xrange [0:" << std::max(1, views.back().iter)
    << "]\nset xtics 1\nif (" << views.back().iter << " > 20) set xtics autofreq\n"
    << "set autoscale yfix\nset offsets 0, 0, graph 0.05, graph 0.05\n"
    << (log_f ? "set logscale y\nset format y '%g'\nset ylabel 'objective f (log scale)'\n" : "set ylabel 'objective f'\n")
    << (constrained ? "unset xlabel\n" : "set xlabel 'iteration'\n");
  const bool known = p.known_optimum_f && (!log_f || *p.known_optimum_f > 0);
  if (known) s << "set key top right\n";
  s << "plot 'convergence.dat' using 1:2 with linespoints pt 7 lw 2 lc rgb '#0072B2' title 'f'";
  if (known)
    s << ", " << plot_number(*p.known_optimum_f) << " with lines dt 4 lw 2 lc rgb '#009E73' title "
      << plot::quoted("known optimum f = " + level_text(*p.known_optimum_f));
  s << "\n";
  if (constrained) {
    s << "unset key\n";
    violation_panel(s, top, ctmin, feasibility);
  }
  s << "unset multiplot\n";
  plot::render_script(s.str(), {{"convergence.dat", d.str()}}, dir / "convergence.png", 800, constrained ? 700 : 450);
}

}  // namespace

void draw_conmin_pictures(const ConminProblem& problem, const std::vector<IterationView>& views,
                          const std::filesystem::path& dir, double ctmin, double feasibility) {
  if (views.empty()) return;
  draw_convergence(problem, views, dir, ctmin, feasibility);
  if (problem.ndv() == 2) draw_path(problem, views, dir);
}

}  // namespace propopt
