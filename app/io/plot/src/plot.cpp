// gnuplot helper: data and script files beside the image; plot_batch.cpp runs gnuplot in that
// folder and renames the finished image into place.
#include "propopt/plot/plot.hpp"

#include "propopt/common/number_text.hpp"
#include "propopt/common/output_text.hpp"
#include "propopt/plot/plot_batch.hpp"
#include "propopt/runtime/atomic_output.hpp"
#include "propopt/runtime/child_process.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <algorithm>
#include <initializer_list>
#include <limits>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace propopt::plot {
namespace {

namespace fs = std::filesystem;

// Concatenation without operator+ chains (GCC 12 reports a false -Wrestrict on those).
std::string join(std::initializer_list<std::string> parts) {
  std::string out;
  for (const auto& p : parts) out += p;
  return out;
}

// A label as a data file's comment line: control characters (a newline would end the comment and
// start a data line) shown as spaces.
std::string comment_text(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  return out;
}

// The numbers of the scripts and data files: 12 significant digits ("NaN" for a missing point).
std::string number(double v) { return propopt_common::plot_number(v, propopt_common::significant(12)); }

// Script preamble: PNG terminal (cairo when this gnuplot has it), output to `outfile`, which the
// run sets to a temporary name and which defaults to the image's own name when re-run by hand.
std::string preamble(const fs::path& png, int width, int height) {
  propopt_common::OutputText s;
  s << "# Made by propopt; re-run in this folder with: gnuplot " << png.stem().string() << ".gp\n"
    << "if (!exists(\"outfile\")) outfile = " << quoted(png.filename().string()) << "\n"
    << "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
    << "  set terminal pngcairo size " << width << "," << height << " noenhanced font \"sans,11\"\n"
    << "} else {\n"
    << "  set terminal png size " << width << "," << height << " noenhanced\n"
    << "}\n"
    << "set output outfile\n";
  return s.str();
}

// Through the one writer: staged in the run's --out transaction (atomic_output.hpp).
void write_file(const fs::path& file, const std::string& text) { OutputDir::write_file(file, text); }

fs::path sibling(const fs::path& png, const std::string& ext) {
  fs::path p = png;
  return p.replace_extension(ext);
}


// The key placement as a gnuplot "set key" line. Below the plot the entries run in rows (as many
// columns as fit), so the key takes height, never the plot's width.
std::string key_line(KeyPlace k) {
  switch (k) {
    case KeyPlace::below: return "set key outside below center horizontal samplen 4 spacing 1.1 width 1 height 1\n";
    case KeyPlace::top_left: return "set key inside top left vertical samplen 4 box opaque\n";
    case KeyPlace::top_right: return "set key inside top right vertical samplen 4 box opaque\n";
    case KeyPlace::bottom_left: return "set key inside bottom left vertical samplen 4 box opaque\n";
    case KeyPlace::bottom_right: return "set key inside bottom right vertical samplen 4 box opaque\n";
    case KeyPlace::none: return "unset key\n";
  }
  return "unset key\n";
}

std::string curve_colour(const LinePlot& plot, std::size_t i) {
  const std::string& own = plot.curves[i].colour;
  return own.empty() ? palette()[i % palette().size()] : own;
}

// The data of a line plot's curves, one gnuplot index each, from index `first`.
void check_curve_sizes(const LinePlot& plot) {
  for (const Curve& c : plot.curves)
    if (c.x.size() != c.y.size()) throw std::runtime_error("plot curve '" + c.label + "': x and y sizes differ");
}

std::string curve_data(const LinePlot& plot) {
  check_curve_sizes(plot);
  propopt_common::OutputText data;
  for (const Curve& c : plot.curves) {
    data << "# " << comment_text(c.label) << "\n";
    for (std::size_t k = 0; k < c.x.size(); ++k) data << number(c.x[k]) << ' ' << number(c.y[k]) << '\n';
    data << "\n\n";  // gnuplot data set separator (index)
  }
  return data.str();
}

// Settings and plot command of one line plot whose curves are the indexes first.. of `dat`.
// Axes end at the data (xfix, yfix) with 4 % room above and below, so no curve touches the frame.
std::string line_body(const LinePlot& plot, const std::string& dat, std::size_t first) {
  propopt_common::OutputText s;
  bool right = false;
  for (const auto& c : plot.curves) right = right || c.right_axis;
  for (const auto& l : plot.reference_lines) right = right || l.right_axis;
  s << "set title " << quoted(plot.title) << "\n"
    << "set xlabel " << quoted(plot.x_label) << "\nset ylabel " << quoted(plot.y_label) << "\n"
    << "set grid lc rgb '#dddddd'\n" << key_line(plot.key)
    << "set autoscale xfix\nset autoscale yfix\nset offsets graph " << number(plot.x_padding) << ", graph "
    << number(plot.x_padding) << ", graph 0.04, graph 0.04\n";
  if (right)
    s << "set y2label " << quoted(plot.y2_label) << "\nset ytics nomirror\nset y2tics\n";
  else
    s << "unset y2label\nset ytics mirror\nunset y2tics\n";
  if (std::isfinite(plot.y_min) && std::isfinite(plot.y_max))
    s << "set yrange [" << number(plot.y_min) << ":" << number(plot.y_max) << "]\n";
  else
    s << "set yrange [*:*]\n";
  if (plot.x_tic_step > 0) s << "set xtics " << number(plot.x_tic_step) << "\n";
  else s << "set xtics autofreq\n";
  if (!plot.y_tic_labels.empty()) {
    s << "set ytics (";
    for (std::size_t i = 0; i < plot.y_tic_labels.size(); ++i)
      s << (i ? ", " : "") << quoted(plot.y_tic_labels[i].second) << " " << number(plot.y_tic_labels[i].first);
    s << ")\n";
  } else {
    s << "set ytics autofreq\n";
  }
  s << "unset arrow\n";
  if (plot.x_zero_line) s << "set arrow from 0, graph 0 to 0, graph 1 nohead lw 1 lc rgb '#555555'\n";
  std::vector<std::string> items;
  for (std::size_t i = 0; i < plot.curves.size(); ++i) {
    const Curve& c = plot.curves[i];
    // A style that sets its own line width keeps it (gnuplot rejects a second one).
    const bool own_width = c.style.find(" lw ") != std::string::npos;
    items.push_back(join({quoted(dat), " index ", std::to_string(first + i), " using 1:2 with ", c.style,
                          own_width ? "" : " lw 2", " lc rgb '", curve_colour(plot, i), "' title ", quoted(c.label),
                          c.right_axis ? " axes x1y2" : " axes x1y1"}));
  }
  const bool one_key = !plot.reference_key.empty();
  for (const auto& l : plot.reference_lines) {
    if (l.curve >= static_cast<int>(plot.curves.size()))
      throw std::runtime_error("plot '" + plot.title + "': reference line '" + l.label + "' names a missing curve");
    const std::string colour = l.curve >= 0 ? curve_colour(plot, static_cast<std::size_t>(l.curve)) : "#555555";
    const std::string title = one_key || l.label.empty() ? std::string("notitle") : "title " + quoted(l.label);
    items.push_back(join({number(l.y), " with lines dt 2 lw 1.5 lc rgb '", colour, "' ", title,
                          l.right_axis ? " axes x1y2" : " axes x1y1"}));
  }
  if (one_key && !plot.reference_lines.empty())
    items.push_back("keyentry with lines dt 2 lw 1.5 lc rgb 'black' title " + quoted(plot.reference_key));
  if (items.empty()) throw std::runtime_error("plot '" + plot.title + "' has nothing to draw");
  s << "plot ";
  for (std::size_t i = 0; i < items.size(); ++i) s << (i ? ", \\\n     " : "") << items[i];
  s << "\n";
  return s.str();
}

}  // namespace

const std::vector<std::string>& palette() {
  // Okabe & Ito (2008), "Color Universal Design": blue, vermillion, bluish green, reddish purple,
  // black, sky blue, orange; their yellow (#F0E442) is left out.
  static const std::vector<std::string> colours{"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                "#000000", "#56B4E9", "#E69F00"};
  return colours;
}

std::string quoted(const std::string& s) {
  // gnuplot substitutes nothing inside single quotes (no backquoted command, no macro, no backslash
  // escape; gnuplot 5 manual, "Strings" and "Substitution"), so ordinary text goes there. Two
  // kinds of character cannot: a control character would end the script line (a newline starts a
  // new command), and a quote, which gnuplot 5.4 reads back wrongly when doubled at the start of a
  // string or twice in a row. Runs of those go in a double-quoted string of their own, a quote as
  // itself and a control character as an octal escape ("\012"); it holds no backquote, so nothing
  // is substituted there either. The pieces are joined with gnuplot's "." (concatenation). NUL
  // cannot be in a gnuplot string: it is shown as "?".
  std::string out, run;
  bool special = false;  // `run` holds quotes and control characters (else ordinary text)
  auto flush = [&] {
    if (run.empty()) return;
    if (!out.empty()) out += '.';
    out += special ? "\"" + run + "\"" : "'" + run + "'";
    run.clear();
  };
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    const bool control = (u < 0x20 && u != 0) || u == 0x7f;
    const bool is_special = control || c == '\'';
    if (is_special != special) flush(), special = is_special;
    if (control) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\%03o", u);
      run += escape;
    } else {
      run += u == 0 ? '?' : c;
    }
  }
  flush();
  return out.empty() ? std::string("''") : out;
}

bool gnuplot_available() {
  static const bool available = run_child({"gnuplot", "--version"}, {}).ok();
  return available;
}

std::string script(const LinePlot& plot, const std::string& dat) {
  check_curve_sizes(plot);
  return line_body(plot, dat, 0);
}

std::string script(const PanelPlot& plot, const std::string& dat) {
  if (plot.panels.empty()) throw std::runtime_error("panel plot '" + plot.title + "' has no panels");
  const std::size_t cols = static_cast<std::size_t>(std::max(1, plot.columns));
  const std::size_t rows = (plot.panels.size() + cols - 1) / cols;
  propopt_common::OutputText s;
  s << "set multiplot layout " << rows << "," << cols << " title " << quoted(plot.title) << "\n";
  std::size_t first = 0;
  for (const auto& p : plot.panels) {
    check_curve_sizes(p);
    s << line_body(p, dat, first);
    first += p.curves.size();
  }
  s << "unset multiplot\n";
  return s.str();
}

Result render(const LinePlot& plot, const fs::path& png) {
  const fs::path dat = sibling(png, ".dat");
  const std::string body = script(plot, dat.filename().string());
  return render_script(body, {{dat.filename().string(), curve_data(plot)}}, png, plot.width, plot.height);
}

Result render(const PanelPlot& plot, const fs::path& png) {
  const fs::path dat = sibling(png, ".dat");
  const std::string body = script(plot, dat.filename().string());
  std::string data;
  for (const auto& p : plot.panels) data += curve_data(p);
  return render_script(body, {{dat.filename().string(), data}}, png, plot.width, plot.height);
}

namespace {

void check_map_sizes(const MapPlot& plot) {
  const std::size_t nx = plot.x.size(), ny = plot.y.size();
  if (nx < 2 || ny < 2 || plot.z.size() != nx * ny)
    throw std::runtime_error("map plot '" + plot.title + "': needs x, y of at least 2 values and z of x.size() * y.size()");
  if (plot.path_x.size() != plot.path_y.size())
    throw std::runtime_error("map plot '" + plot.title + "': path x and y sizes differ");
}

// The range of the map's finite values (one value for a flat or empty map).
void map_z_range(const MapPlot& plot, double& zmin, double& zmax) {
  zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
  for (double v : plot.z)
    if (std::isfinite(v)) zmin = std::min(zmin, v), zmax = std::max(zmax, v);
  if (!(zmin < zmax)) zmin = zmax = std::isfinite(zmin) ? zmin : 0.0;
}

// The map's data: index 0 the grid (one scan line per y value, pm3d format), index 1 the path,
// index 2.. one marker each.
std::string map_data(const MapPlot& plot) {
  check_map_sizes(plot);
  const std::size_t nx = plot.x.size(), ny = plot.y.size();
  propopt_common::OutputText data;
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i)
      data << number(plot.x[i]) << ' ' << number(plot.y[j]) << ' ' << number(plot.z[j * nx + i]) << '\n';
    data << '\n';
  }
  data << "\n";
  data << "# path\n";
  for (std::size_t k = 0; k < plot.path_x.size(); ++k) data << number(plot.path_x[k]) << ' ' << number(plot.path_y[k]) << '\n';
  if (plot.path_x.empty()) data << "NaN NaN\n";
  data << "\n\n";
  for (const auto& m : plot.markers) data << "# " << comment_text(m.label) << "\n" << number(m.x) << ' ' << number(m.y) << "\n\n\n";
  return data.str();
}

}  // namespace

std::string script(const MapPlot& plot, const std::string& dat) {
  check_map_sizes(plot);
  double zmin = 0, zmax = 0;
  map_z_range(plot, zmin, zmax);
  // The colour scale spans the map's own values (the path and markers are drawn at its floor, so
  // they must not stretch it to 0).
  const std::string floor_z = number(zmin), f = quoted(dat);
  propopt_common::OutputText script;
  // The colour bar's label sits beyond its tic numbers (offset), the key below the map in a margin
  // of its own (fixed margins: splot does not make room for an outside key): none covers another or
  // the map. A light palette (pale to mid blue, no yellow) keeps the black path, the contours and
  // the markers readable at both ends of the scale.
  script << "set title " << quoted(plot.title) << " offset 0,-0.5\n"
         << "set xlabel " << quoted(plot.x_label) << "\nset ylabel " << quoted(plot.y_label) << "\n"
         << "set cblabel " << quoted(plot.z_label) << " offset 2,0\n"
         << "set lmargin at screen 0.10\nset rmargin at screen 0.80\nset tmargin at screen 0.92\n"
         << "set bmargin at screen 0.22\n"
         << "set palette defined (0 '#f2f0f7', 0.5 '#9ecae1', 1 '#3182bd')\n"
         << "set view map\nset pm3d at b\n"
         << "set key at screen 0.45, screen 0.10 center horizontal samplen 4 spacing 1.1 width 1 maxrows 2\n"
         << "set autoscale xfix\nset autoscale yfix\n";
  if (zmin < zmax)
    script << "set cbrange [" << number(zmin) << ":" << number(zmax) << "]\nset zrange [" << number(zmin) << ":"
           << number(zmax) << "]\n";
  if (plot.contours)
    script << "set contour base\nset cntrparam levels auto " << plot.contour_levels << "\nunset clabel\n";
  // The map, its contour lines (no surface), then the path and the markers at the map's floor on
  // top. The path is black over a wider white line: visible on every colour of the map, and its
  // key sample (black) on the white key.
  std::vector<std::string> items{f + " index 0 using 1:2:3 with pm3d nocontours notitle"};
  if (plot.contours)
    items.push_back(f + " index 0 using 1:2:3 with lines lc rgb '#555555' nosurface notitle");
  if (!plot.path_x.empty()) {
    items.push_back(f + " index 1 using 1:2:(" + floor_z + ") with lines lw 5 lc rgb 'white' nocontours notitle");
    items.push_back(f + " index 1 using 1:2:(" + floor_z + ") with linespoints lw 2 pt 7 ps 0.9 lc rgb 'black' nocontours title " +
                    quoted(plot.path_label));
  }
  for (std::size_t k = 0; k < plot.markers.size(); ++k)
    items.push_back(f + " index " + std::to_string(2 + k) + " using 1:2:(" + floor_z + ") with " + plot.markers[k].style +
                    " nocontours title " + quoted(plot.markers[k].label));
  script << "splot ";
  for (std::size_t i = 0; i < items.size(); ++i) script << (i ? ", \\\n      " : "") << items[i];
  script << "\n";
  return script.str();
}

Result render(const MapPlot& plot, const fs::path& png) {
  const fs::path dat = sibling(png, ".dat");
  const std::string data = map_data(plot);
  return render_script(script(plot, dat.filename().string()), {{dat.filename().string(), data}}, png, plot.width,
                       plot.height);
}

Result render_script(const std::string& body, const std::vector<DataFile>& data, const fs::path& png, int width,
                     int height, const std::vector<std::string>& remove_after) {
  const fs::path dir = png.parent_path();
  for (const auto& d : data) write_file(dir / d.name, d.contents);
  write_file(sibling(png, ".gp"), preamble(png, width, height) + body);
  return submit({png, remove_after});
}

}  // namespace propopt::plot
