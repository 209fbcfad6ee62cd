#include "conmin_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "plot.hpp"

namespace propopt {

namespace {

// Colours of the constraints' lines and shading (colour-blind safe, Okabe-Ito).
constexpr const char* kConstraintColours[] = {"#D55E00", "#0072B2", "#009E73", "#CC79A7", "#E69F00", "#56B4E9"};

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return std::isfinite(v) ? s.str() : "NaN";
}

std::string colour(std::size_t j) { return kConstraintColours[j % std::size(kConstraintColours)]; }

struct Box {
  double x0, x1, y0, y1;
};

// The region the run visited (iterates and trial points), padded by 8 % on each side.
Box visited_box(const std::vector<IterationView>& views) {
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
  auto pad = [](double& lo, double& hi) {
    const double w = hi - lo;
    const double p = w > 0 ? 0.08 * w : std::max(0.5, 0.1 * std::abs(lo));
    lo -= p, hi += p;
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

void draw_path(const ConminProblem& p, const std::vector<IterationView>& views, const std::filesystem::path& dir) {
  const Box b = visited_box(views);
  const int n = 121;
  const std::size_t m = p.ncon();
  std::ostringstream fgrid;
  std::vector<double> fvalues;
  std::vector<std::vector<double>> gvalues(m);
  for (int jy = 0; jy < n; ++jy) {
    const double y = b.y0 + (b.y1 - b.y0) * jy / (n - 1);
    for (int ix = 0; ix < n; ++ix) {
      const double x = b.x0 + (b.x1 - b.x0) * ix / (n - 1);
      const auto e = p.evaluate(std::vector<double>{x, y});
      fgrid << num(x) << ' ' << num(y) << ' ' << num(e.obj) << '\n';
      fvalues.push_back(e.obj);
      for (std::size_t j = 0; j < m; ++j) gvalues[j].push_back(e.g[j]);
    }
    fgrid << '\n';
  }
  // Each constraint's grid with its shading alpha; which constraints show a side and a line here.
  std::vector<std::ostringstream> ggrid(m);
  std::vector<bool> shaded(m, false), crossed(m, false);
  for (std::size_t j = 0; j < m; ++j) {
    const auto alpha = infeasible_alpha(gvalues[j], n, 6);
    bool feasible_somewhere = false;
    for (int jy = 0; jy < n; ++jy) {
      const double y = b.y0 + (b.y1 - b.y0) * jy / (n - 1);
      for (int ix = 0; ix < n; ++ix) {
        const double x = b.x0 + (b.x1 - b.x0) * ix / (n - 1), g = gvalues[j][jy * n + ix];
        ggrid[j] << num(x) << ' ' << num(y) << ' ' << num(g) << ' ' << alpha[jy * n + ix] << '\n';
        shaded[j] = shaded[j] || g > 0;
        feasible_somewhere = feasible_somewhere || g <= 0;
      }
      ggrid[j] << '\n';
    }
    crossed[j] = shaded[j] && feasible_somewhere;
  }
  // Iterates (index 0), trial points (index 1), start and end.
  std::ostringstream path;
  for (const auto& v : views) path << num(v.x[0]) << ' ' << num(v.x[1]) << ' ' << v.iter << '\n';
  path << "\n\n";
  bool trials = false;
  for (const auto& v : views)
    for (const auto& t : v.trials) path << num(t.x[0]) << ' ' << num(t.x[1]) << '\n', trials = true;
  if (!trials) path << "NaN NaN\n";
  // Start (index 2) and end (index 3) as markers with legend entries (text labels would sit on the path).
  path << "\n\n" << num(views.front().x[0]) << ' ' << num(views.front().x[1]) << "\n\n\n"
       << num(views.back().x[0]) << ' ' << num(views.back().x[1]) << '\n';
  std::vector<plot::DataFile> data{{"path_f.dat", fgrid.str()}, {"path_iterates.dat", path.str()}};
  for (std::size_t j = 0; j < m; ++j) data.push_back({"path_g" + std::to_string(j + 1) + ".dat", ggrid[j].str()});

  std::ostringstream s;
  const auto levels = contour_levels(fvalues, 14);
  // Contour lines into tables first (gnuplot draws contours only in splot), then one 2-D plot.
  s << "set contour base\nunset surface\nset view map\nset cntrparam levels discrete ";
  for (std::size_t k = 0; k < levels.size(); ++k) s << (k ? "," : "") << num(levels[k]);
  s << "\nset table 'path_f_contours.tab'\nsplot 'path_f.dat' using 1:2:3 with lines\nunset table\n"
    << "set cntrparam levels discrete 0\n";
  for (std::size_t j = 0; j < m; ++j)
    s << "set table 'path_g" << j + 1 << "_zero.tab'\nsplot 'path_g" << j + 1 << ".dat' using 1:2:3 with lines\nunset table\n";
  s << "unset contour\nset surface\n"
    << "set title " << plot::quoted("CONMIN's path: " + p.name) << "\n"
    << "set xlabel " << plot::quoted(p.variable_names[0]) << "\nset ylabel " << plot::quoted(p.variable_names[1]) << "\n"
    << "set xrange [" << num(b.x0) << ":" << num(b.x1) << "]\nset yrange [" << num(b.y0) << ":" << num(b.y1) << "]\n"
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
    items.push_back("'path_" + gj + ".dat' using 1:2:(" + std::to_string(r) + "):(" + std::to_string(g) + "):(" +
                    std::to_string(bl) + "):4 with rgbalpha notitle");
    items.push_back("keyentry with boxes fs transparent solid 0.45 noborder fc rgb '" + c + "' title '" + gj +
                    (crossed[j] ? " > 0 (infeasible side)'" : " > 0 everywhere shown'"));
    if (crossed[j])
      items.push_back("'path_" + gj + "_zero.tab' using 1:2 with lines lw 3 lc rgb '" + c + "' title '" + gj + " = 0'");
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
          s << "set arrow from " << num(bound) << "," << num(b.y0) << " to " << num(bound) << "," << num(b.y1)
            << " nohead dt 2 lw 2 lc rgb 'black'\n";
        else
          s << "set arrow from " << num(b.x0) << "," << num(bound) << " to " << num(b.x1) << "," << num(bound)
            << " nohead dt 2 lw 2 lc rgb 'black'\n";
      }
    if (any) items.push_back("keyentry with lines dt 2 lw 2 lc rgb 'black' title 'bounds'");
  }
  items.push_back("'path_iterates.dat' index 1 using 1:2 with points pt 6 ps 0.9 lc rgb '#7b3294' title 'line-search trials'");
  items.push_back("'path_iterates.dat' index 0 using 1:2 with linespoints pt 7 ps 1.2 lw 2 lc rgb 'black' title 'iterates'");
  // Start and end in black with their own shapes (a coloured marker vanishes on a shading of its colour).
  items.push_back("'path_iterates.dat' index 2 using 1:2 with points pt 4 ps 2.4 lw 2.5 lc rgb 'black' title 'start'");
  items.push_back("'path_iterates.dat' index 3 using 1:2 with points pt 6 ps 3 lw 2.5 lc rgb 'black' title 'end'");
  s << "plot ";
  for (std::size_t k = 0; k < items.size(); ++k) s << (k ? ", \\\n     " : "") << items[k];
  s << "\n";
  plot::render_script(s.str(), data, dir / "path.png", 900, 800);
}

void draw_convergence(const ConminProblem& p, const std::vector<IterationView>& views, const std::filesystem::path& dir,
                      double ctmin, double feasibility) {
  std::ostringstream d;
  double top = std::max(ctmin, feasibility);  // the violation axis shows both tolerance lines
  for (const auto& v : views) {
    const double viol = largest_violation(v.g);
    d << v.iter << ' ' << num(v.f) << ' ' << num(viol) << '\n';
    if (std::isfinite(viol)) top = std::max(top, viol);
  }
  std::ostringstream s;
  const bool constrained = p.ncon() > 0;
  // The objective panel needs no key (its axis says what it is); the violation panel's key goes
  // below it, clear of both panels' curves.
  s << "set multiplot layout " << (constrained ? 2 : 1) << ",1 title " << plot::quoted("Convergence: " + p.name) << "\n"
    << "set grid lc rgb '#dddddd'\nunset key\nset xrange [0:" << std::max(1, views.back().iter)
    << "]\nset xtics 1\nif (" << views.back().iter << " > 20) set xtics autofreq\n"
    << "set autoscale yfix\nset offsets 0, 0, graph 0.05, graph 0.05\n"
    << "set ylabel 'objective f'\n" << (constrained ? "unset xlabel\n" : "set xlabel 'iteration'\n")
    << "plot 'convergence.dat' using 1:2 with linespoints pt 7 lw 2 lc rgb '#0072B2' title 'f'\n";
  if (constrained)
    s << "set xlabel 'iteration'\nset ylabel 'largest violation max(0, g_j)'\n"
      << "set key outside below center horizontal samplen 4 width 1 height 1\nset offsets 0, 0, 0, 0\n"
      << "set yrange [0:" << num(1.12 * top) << "]\n"
      << "plot 'convergence.dat' using 1:3 with linespoints pt 5 lw 2 lc rgb '#D55E00' title 'largest violation', "
      << num(ctmin) << " with lines dt 2 lw 2 lc rgb '#555555' title 'CTMIN (CONMIN tolerates)', " << num(feasibility)
      << " with lines dt 3 lw 2 lc rgb '#0072B2' title 'verdict tolerance'\n";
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
