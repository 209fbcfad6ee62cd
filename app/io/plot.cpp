// gnuplot helper: data and script files beside the image, gnuplot run in that folder, image
// written under a temporary name and renamed, so a failed run leaves no partial PNG.
#include "plot.hpp"

#include <cmath>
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

// A string for a double-quoted gnuplot string (no enhanced text: labels are shown as written).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// Single-quoted for /bin/sh.
std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Concatenation without operator+ chains (GCC 12 reports a false -Wrestrict on those).
std::string join(std::initializer_list<std::string> parts) {
  std::string out;
  for (const auto& p : parts) out += p;
  return out;
}

std::string number(double v) {
  if (!std::isfinite(v)) return "NaN";
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// Script preamble: PNG terminal (cairo when this gnuplot has it), output to `outfile`, which the
// run sets to a temporary name and which defaults to the image's own name when re-run by hand.
std::string preamble(const fs::path& png, int width, int height) {
  std::ostringstream s;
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

void write_file(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + file.string() + "'");
}

// Runs gnuplot on the script in the image's folder and renames the temporary image into place.
Result run_gnuplot(const fs::path& png) {
  if (!gnuplot_available()) {
    Result r{false, "warning: gnuplot not found: no image " + png.string() + " (data and script written beside it)"};
    std::cerr << r.message << '\n';
    return r;
  }
  const fs::path dir = png.parent_path().empty() ? fs::path(".") : png.parent_path();
  const std::string stem = png.stem().string();
  const std::string tmp = join({".", png.filename().string(), ".tmp"});
  const std::string log = join({".", stem, ".gnuplot.log"});
  const std::string script = join({stem, ".gp"});
  const std::string cmd = join({"cd ", shell_quoted(dir.string()), " && gnuplot -e ",
                                shell_quoted(join({"outfile='", tmp, "'"})), " ", shell_quoted(script),
                                " >/dev/null 2>", shell_quoted(log)});
  const int status = std::system(cmd.c_str());
  std::error_code ec;
  if (status != 0 || !fs::exists(dir / tmp, ec) || fs::file_size(dir / tmp, ec) == 0) {
    fs::remove(dir / tmp, ec);
    Result r{false, join({"warning: gnuplot failed on ", (dir / script).string(), " (see ", (dir / log).string(),
                          "): no image"})};
    std::cerr << r.message << '\n';
    return r;
  }
  fs::rename(dir / tmp, png, ec);
  if (ec) throw std::runtime_error(join({"cannot rename the image into '", png.string(), "': ", ec.message()}));
  fs::remove(dir / log, ec);
  return {true, {}};
}

fs::path sibling(const fs::path& png, const std::string& ext) {
  fs::path p = png;
  return p.replace_extension(ext);
}

}  // namespace

bool gnuplot_available() {
  static const bool available = std::system("gnuplot --version >/dev/null 2>&1") == 0;
  return available;
}

Result render(const LinePlot& plot, const fs::path& png) {
  std::ostringstream data, script;
  bool right = false;
  for (std::size_t i = 0; i < plot.curves.size(); ++i) {
    const Curve& c = plot.curves[i];
    if (c.x.size() != c.y.size())
      throw std::runtime_error("plot curve '" + c.label + "': x and y sizes differ");
    data << "# " << c.label << "\n";
    for (std::size_t k = 0; k < c.x.size(); ++k) data << number(c.x[k]) << ' ' << number(c.y[k]) << '\n';
    data << "\n\n";  // gnuplot data set separator (index)
    right = right || c.right_axis;
  }
  for (const auto& l : plot.reference_lines) right = right || l.right_axis;
  const fs::path dat = sibling(png, ".dat");
  script << "set title " << quoted(plot.title) << "\n"
         << "set xlabel " << quoted(plot.x_label) << "\nset ylabel " << quoted(plot.y_label) << "\n"
         << "set grid\nset key outside right top\n";
  if (right) script << "set y2label " << quoted(plot.y2_label) << "\nset ytics nomirror\nset y2tics\n";
  std::vector<std::string> items;
  for (std::size_t i = 0; i < plot.curves.size(); ++i) {
    const Curve& c = plot.curves[i];
    items.push_back(quoted(dat.filename().string()) + " index " + std::to_string(i) + " using 1:2 with " + c.style +
                    " lw 2 title " + quoted(c.label) + (c.right_axis ? " axes x1y2" : " axes x1y1"));
  }
  for (const auto& l : plot.reference_lines)
    items.push_back(number(l.y) + " with lines dt 2 lw 1.5 title " + quoted(l.label) +
                    (l.right_axis ? " axes x1y2" : " axes x1y1"));
  if (items.empty()) throw std::runtime_error("plot '" + plot.title + "' has nothing to draw");
  script << "plot ";
  for (std::size_t i = 0; i < items.size(); ++i) script << (i ? ", \\\n     " : "") << items[i];
  script << "\n";
  return render_script(script.str(), {{dat.filename().string(), data.str()}}, png, plot.width, plot.height);
}

Result render(const MapPlot& plot, const fs::path& png) {
  const std::size_t nx = plot.x.size(), ny = plot.y.size();
  if (nx < 2 || ny < 2 || plot.z.size() != nx * ny)
    throw std::runtime_error("map plot '" + plot.title + "': needs x, y of at least 2 values and z of x.size() * y.size()");
  if (plot.path_x.size() != plot.path_y.size())
    throw std::runtime_error("map plot '" + plot.title + "': path x and y sizes differ");
  std::ostringstream data, script;
  // index 0: the grid, one scan line per y value (pm3d format)
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i)
      data << number(plot.x[i]) << ' ' << number(plot.y[j]) << ' ' << number(plot.z[j * nx + i]) << '\n';
    data << '\n';
  }
  data << "\n";
  // The colour scale spans the map's own values (the path and markers are drawn at its floor, so
  // they must not stretch it to 0).
  double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
  for (double v : plot.z)
    if (std::isfinite(v)) zmin = std::min(zmin, v), zmax = std::max(zmax, v);
  if (!(zmin < zmax)) zmin = zmax = std::isfinite(zmin) ? zmin : 0.0;
  const std::string floor_z = number(zmin);
  // index 1: the path; index 2..: one marker each
  data << "# path\n";
  for (std::size_t k = 0; k < plot.path_x.size(); ++k) data << number(plot.path_x[k]) << ' ' << number(plot.path_y[k]) << '\n';
  if (plot.path_x.empty()) data << "NaN NaN\n";
  data << "\n\n";
  for (const auto& m : plot.markers) data << "# " << m.label << "\n" << number(m.x) << ' ' << number(m.y) << "\n\n\n";
  const fs::path dat = sibling(png, ".dat");
  const std::string f = quoted(dat.filename().string());
  script << "set title " << quoted(plot.title) << "\n"
         << "set xlabel " << quoted(plot.x_label) << "\nset ylabel " << quoted(plot.y_label) << "\n"
         << "set cblabel " << quoted(plot.z_label) << "\n"
         << "set view map\nset pm3d at b\nset key outside right bottom\nset autoscale xfix\nset autoscale yfix\n";
  if (zmin < zmax) script << "set cbrange [" << number(zmin) << ":" << number(zmax) << "]\nset zrange [" << number(zmin) << ":" << number(zmax) << "]\n";
  if (plot.contours)
    script << "set contour base\nset cntrparam levels auto " << plot.contour_levels << "\nunset clabel\n";
  // The map, its contour lines (no surface), then the path and the markers at the map's floor on top.
  std::vector<std::string> items{f + " index 0 using 1:2:3 with pm3d nocontours notitle"};
  if (plot.contours)
    items.push_back(f + " index 0 using 1:2:3 with lines lc rgb \"black\" nosurface notitle");
  if (!plot.path_x.empty())
    items.push_back(f + " index 1 using 1:2:(" + floor_z + ") with linespoints lw 2 pt 6 lc rgb \"white\" nocontours title " +
                    quoted(plot.path_label));
  for (std::size_t k = 0; k < plot.markers.size(); ++k)
    items.push_back(f + " index " + std::to_string(2 + k) + " using 1:2:(" + floor_z + ") with " + plot.markers[k].style +
                    " nocontours title " + quoted(plot.markers[k].label));
  script << "splot ";
  for (std::size_t i = 0; i < items.size(); ++i) script << (i ? ", \\\n      " : "") << items[i];
  script << "\n";
  return render_script(script.str(), {{dat.filename().string(), data.str()}}, png, plot.width, plot.height);
}

Result render_script(const std::string& body, const std::vector<DataFile>& data, const fs::path& png, int width,
                     int height) {
  const fs::path dir = png.parent_path();
  for (const auto& d : data) write_file(dir / d.name, d.contents);
  write_file(sibling(png, ".gp"), preamble(png, width, height) + body);
  return run_gnuplot(png);
}

}  // namespace propopt::plot
