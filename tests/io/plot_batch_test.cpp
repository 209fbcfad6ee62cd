// The plot batch: the images of a run drawn by one gnuplot process, fed the scripts one
// after another with `reset session` between them, are byte for byte the images one process per
// image draws; a failing script costs only its own image (an error naming it, no temporary left);
// an image gnuplot left incomplete (no IEND chunk) is never renamed into place.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cli_run.hpp"  // legacy::TempDir
#include "propopt/base/errors.hpp"
#include "propopt/plot/plot.hpp"
#include "propopt/plot/plot_batch.hpp"

namespace fs = std::filesystem;
namespace plot = propopt::plot;

namespace {

std::string bytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Hidden files (temporaries: .propopt-tmp.<pid>.<n>.<name>, drivers, logs) left in a folder.
std::vector<std::string> hidden_files(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().front() == '.') names.push_back(e.path().filename().string());
  return names;
}

plot::LinePlot line_plot() {
  plot::LinePlot p;
  p.title = "C_T over theta";
  p.x_label = "theta (deg)";
  p.y_label = "C_T";
  p.curves.push_back({"composite", {-90, -45, 0, 45, 90}, {0.10, 0.12, 0.13, 0.12, 0.10}, "linespoints", false, {}});
  p.curves.push_back({"eta", {-90, 0, 90}, {0.7, 0.8, 0.7}, "lines", true, {}});
  p.reference_lines.push_back({"metallic blade", 0.11, false, 0});
  p.y2_label = "eta";
  return p;
}

plot::MapPlot map_plot() {
  plot::MapPlot m;
  m.title = "landscape";
  for (int i = 0; i < 7; ++i) m.x.push_back(-90 + 30 * i);
  for (int j = 0; j < 5; ++j) m.y.push_back(-90 + 45 * j);
  for (double y : m.y)
    for (double x : m.x) m.z.push_back(1.0 - (x * x + 0.5 * y * y) / 16200.0);
  m.path_x = {0, 10, 20};
  m.path_y = {0, -5, -10};
  m.path_label = "CONMIN iterates";
  m.markers.push_back({"paper's optimum", 20, -10});
  return m;
}

plot::PanelPlot panel_plot() {
  plot::PanelPlot p;
  p.title = "two panels";
  p.columns = 2;
  p.panels = {line_plot(), line_plot()};
  p.panels[1].key = plot::KeyPlace::top_left;
  return p;
}

// The three kinds of image of a reproduction, into `dir`.
void render_all(const fs::path& dir) {
  EXPECT_FALSE(plot::render(line_plot(), dir / "fig5_CT.png").failed());
  EXPECT_FALSE(plot::render(map_plot(), dir / "landscape_2_max-CT.png").failed());
  EXPECT_FALSE(plot::render(panel_plot(), dir / "fig6_CP.png").failed());
}

}  // namespace

TEST(PlotBatch, OneProcessDrawsTheSameBytesAsOneProcessPerImage) {
  if (!plot::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const legacy::TempDir single_tmp("batch_single"), batched_tmp("batch_one");
  const fs::path& single = single_tmp.path();
  const fs::path& batched = batched_tmp.path();
  render_all(single);  // no batch open: one gnuplot process per image
  plot::Batch batch(1);
  render_all(batched);
  EXPECT_FALSE(fs::exists(batched / "fig5_CT.png"));  // queued, not yet drawn
  EXPECT_TRUE(batch.finish().empty());
  EXPECT_EQ(batch.images(), 3u);
  EXPECT_EQ(batch.processes_used(), 1);
  for (const char* f : {"fig5_CT.png", "landscape_2_max-CT.png", "fig6_CP.png"}) {
    ASSERT_TRUE(fs::exists(batched / f)) << f;
    EXPECT_EQ(bytes(single / f), bytes(batched / f)) << f << " differs between one process and one per image";
  }
  EXPECT_TRUE(hidden_files(single).empty());
  EXPECT_TRUE(hidden_files(batched).empty());
}

TEST(PlotBatch, TwoProcessesDrawTheSameBytes) {
  if (!plot::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const legacy::TempDir one_tmp("batch_p1"), two_tmp("batch_p2");
  const fs::path& one = one_tmp.path();
  const fs::path& two = two_tmp.path();
  {
    plot::Batch batch(1);
    render_all(one);
    EXPECT_TRUE(batch.finish().empty());
  }
  plot::Batch batch(2);
  render_all(two);
  EXPECT_TRUE(batch.finish().empty());
  EXPECT_EQ(batch.processes_used(), 2);
  for (const char* f : {"fig5_CT.png", "landscape_2_max-CT.png", "fig6_CP.png"})
    EXPECT_EQ(bytes(one / f), bytes(two / f)) << f;
  EXPECT_TRUE(hidden_files(two).empty());
}

// A failed figure is an error (OutputError, exit 4 in the tool), not a silent success.
TEST(PlotBatch, ABrokenScriptIsAnOutputErrorNamingItsImageAndTheOthersAreStillDrawn) {
  if (!plot::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const legacy::TempDir tmp("batch_broken");
  const fs::path& dir = tmp.path();
  plot::Batch batch(1);
  EXPECT_FALSE(plot::render(line_plot(), dir / "before.png").failed());
  EXPECT_FALSE(plot::render_script("plot no_such_function(x)\n", {}, dir / "broken.png", 400, 300).failed());
  EXPECT_FALSE(plot::render(line_plot(), dir / "after.png").failed());
  try {
    batch.finish();
    FAIL() << "no error";
  } catch (const propopt::OutputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find((dir / "broken.png").string()), std::string::npos) << message;
    EXPECT_NE(message.find("no_such_function"), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(dir / "broken.png"));
  EXPECT_TRUE(fs::exists(dir / "broken.gp"));  // kept, to be run by hand
  // The process stopped at the broken script; a new one drew the image after it.
  EXPECT_TRUE(fs::exists(dir / "before.png"));
  EXPECT_TRUE(fs::exists(dir / "after.png"));
  EXPECT_EQ(bytes(dir / "before.png"), bytes(dir / "after.png"));
  EXPECT_TRUE(hidden_files(dir).empty());
}

TEST(PlotBatch, ATruncatedPngWithoutIendIsNotRenamedIntoPlace) {
  if (!plot::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const legacy::TempDir tmp("batch_truncated");
  const fs::path& dir = tmp.path();
  // gnuplot exits 0, but its image is cut after 300 bytes: the PNG signature, no IEND chunk.
  const std::string body =
      "plot x\nunset output\n"
      "system(sprintf(\"head -c 300 '%s' > '%s.part' && mv '%s.part' '%s'\", outfile, outfile, outfile, outfile))\n";
  try {
    plot::render_script(body, {}, dir / "cut.png", 400, 300);  // no batch: drawn now
    FAIL() << "no error";
  } catch (const propopt::OutputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find((dir / "cut.png").string()), std::string::npos) << message;
    EXPECT_NE(message.find("incomplete"), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(dir / "cut.png"));
  EXPECT_TRUE(hidden_files(dir).empty());
}
