// The gnuplot helper: a line plot and a map with a path and markers become PNG files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "propopt/plot/plot.hpp"
#include "propopt/runtime/atomic_output.hpp"

namespace fs = std::filesystem;

namespace {

bool is_png(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && sig[1] == 'P' && sig[2] == 'N' && sig[3] == 'G';
}

}  // namespace

TEST(Plot, LinePlotWithReferenceLineWritesAPng) {
  if (!propopt::plot::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = fs::temp_directory_path() / "propopt_plot_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  propopt::plot::LinePlot p;
  p.title = "test";
  p.x_label = "x";
  p.y_label = "y";
  p.curves.push_back({"x^2", {0, 1, 2, 3}, {0, 1, 4, 9}, "linespoints", false, {}});
  p.curves.push_back({"right", {0, 1, 2, 3}, {1, 0.5, NAN, 0.2}, "lines", true, {}});
  p.curves.push_back({"own width", {0, 1}, {2, 3}, "points pt 8 ps 2 lw 3", false, {}});  // no second lw
  p.reference_lines.push_back({"paper", 5.0});
  const auto r = propopt::plot::render(p, dir / "line.png");
  EXPECT_TRUE(r.image_written) << r.message;
  EXPECT_TRUE(is_png(dir / "line.png"));
  EXPECT_TRUE(fs::exists(dir / "line.gp"));
  EXPECT_FALSE(fs::exists(propopt::OutputDir::temporary_path(dir, "line.png")));
  fs::remove_all(dir);
}

TEST(Plot, MapWithPathAndMarkersWritesAPng) {
  if (!propopt::plot::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = fs::temp_directory_path() / "propopt_map_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  propopt::plot::MapPlot m;
  m.title = "map";
  for (int i = 0; i < 5; ++i) m.x.push_back(i);
  for (int j = 0; j < 4; ++j) m.y.push_back(j);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 5; ++i) m.z.push_back((i - 2.0) * (i - 2.0) + (j - 1.5) * (j - 1.5));
  m.path_x = {0, 1, 2};
  m.path_y = {0, 1, 1.5};
  m.path_label = "path";
  m.markers.push_back({"optimum", 2.0, 1.5});
  const auto r = propopt::plot::render(m, dir / "map.png");
  EXPECT_TRUE(r.image_written) << r.message;
  EXPECT_TRUE(is_png(dir / "map.png"));
  fs::remove_all(dir);
}

TEST(Plot, MismatchedCurveIsRejected) {
  propopt::plot::LinePlot p;
  p.curves.push_back({"bad", {0, 1}, {0}, "lines", false, {}});
  EXPECT_THROW(propopt::plot::render(p, fs::temp_directory_path() / "never.png"), std::runtime_error);
}

// Legibility rules, read from the scripts: they hold with or without gnuplot.
namespace {

int hex(const std::string& c, int at) { return std::stoi(c.substr(at, 2), nullptr, 16); }

}  // namespace

// Okabe-Ito's yellow (#F0E442) and gnuplot's default yellow line are unreadable on white: every
// palette colour is darker than 0.7 in relative luminance (Rec. 709 weights) and none is yellow.
TEST(PlotLegibility, ThePaletteHasNoYellow) {
  ASSERT_GE(propopt::plot::palette().size(), 6u);
  for (const auto& c : propopt::plot::palette()) {
    ASSERT_EQ(c.size(), 7u) << c;
    const int r = hex(c, 1), g = hex(c, 3), b = hex(c, 5);
    EXPECT_LT(0.2126 * r + 0.7152 * g + 0.0722 * b, 0.7 * 255) << c;
    EXPECT_FALSE(r > 0xC0 && g > 0xC0 && b < 0x80) << c;
  }
}

TEST(PlotLegibility, ALinePlotHasItsKeyBelowAndAxesEndingAtTheData) {
  propopt::plot::LinePlot p;
  p.curves.push_back({"a curve with a long label, J = 0.45, beta75 = 15", {0, 1}, {0, 1}, "lines", false, {}});
  const std::string s = propopt::plot::script(p, "p.dat");
  EXPECT_NE(s.find("set key outside below"), std::string::npos) << s;
  EXPECT_EQ(s.find("outside right"), std::string::npos) << s;
  EXPECT_NE(s.find("set autoscale xfix"), std::string::npos) << s;
  EXPECT_NE(s.find("set autoscale yfix"), std::string::npos) << s;
  p.key = propopt::plot::KeyPlace::top_left;
  EXPECT_NE(propopt::plot::script(p, "p.dat").find("set key inside top left"), std::string::npos);
}

TEST(PlotLegibility, AReferenceLineIsDashedInItsCurvesColour) {
  propopt::plot::LinePlot p;
  p.curves.push_back({"J = 0.45", {0, 1}, {0, 1}, "lines", false, {}});
  p.curves.push_back({"J = 0.5", {0, 1}, {1, 2}, "lines", false, {}});
  p.reference_lines.push_back({"metal, J = 0.5", 1.5, false, 1});
  const std::string s = propopt::plot::script(p, "p.dat");
  const std::string second = propopt::plot::palette()[1];
  EXPECT_NE(s.find("1.5 with lines dt 2 lw 1.5 lc rgb '" + second + "' title 'metal, J = 0.5'"), std::string::npos) << s;
  p.reference_lines.back().curve = 2;  // no such curve
  EXPECT_THROW(propopt::plot::script(p, "p.dat"), std::runtime_error);
}

// The landscape: the colour bar's label is moved beyond its tic numbers, the path is black (on a
// white underlay, untitled) so that its key sample shows on the white key, the map's palette is an
// explicit one without yellow and the key has a margin of its own below the map.
TEST(PlotLegibility, TheMapsColourBarLabelAndPathAreReadable) {
  propopt::plot::MapPlot m;
  m.z_label = "C_T";
  m.x = {0, 1};
  m.y = {0, 1};
  m.z = {0, 1, 2, 3};
  m.path_x = {0, 1};
  m.path_y = {0, 1};
  m.path_label = "CONMIN path";
  const std::string s = propopt::plot::script(m, "m.dat");
  EXPECT_NE(s.find("set cblabel 'C_T' offset"), std::string::npos) << s;
  EXPECT_NE(s.find("lc rgb 'black' nocontours title 'CONMIN path'"), std::string::npos) << s;
  EXPECT_EQ(s.find("'white' nocontours title"), std::string::npos) << s;
  EXPECT_NE(s.find("set palette defined"), std::string::npos) << s;
  EXPECT_NE(s.find("set key at screen"), std::string::npos) << s;  // below the map, in its own margin
  EXPECT_NE(s.find("set bmargin at screen"), std::string::npos) << s;
}
