// A full disk while gnuplot writes an image: gnuplot itself says nothing, its PNG is
// cut; the error names the image and the system's reason ("No space left on device"), not just
// "incomplete image". A tmpfs of 64 KiB, filled to 16 KiB short (the script and its data fit,
// the image does not); skipped where mounting is not permitted.
#include <gtest/gtest.h>

#include <sys/mount.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.hpp"  // legacy::TempDir
#include "propopt/base/errors.hpp"
#include "propopt/plot/plot.hpp"

namespace fs = std::filesystem;
namespace plot = propopt::plot;

TEST(PlotFullDisk, AnImageCutByAFullDiskGivesTheSystemsReason) {
  if (!plot::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const legacy::TempDir tmp("plot_full");
  const fs::path mnt = tmp / "mnt";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0) GTEST_SKIP() << "cannot mount a tmpfs here";
  struct Unmount {
    fs::path p;
    ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
  } unmount{mnt};
  std::ofstream(mnt / "filler") << std::string(48 * 1024, 'x');
  plot::LinePlot p;
  p.title = "C_T over theta";
  p.curves.push_back({"composite", {-90, -45, 0, 45, 90}, {0.10, 0.12, 0.13, 0.12, 0.10}, "linespoints", false, {}});
  try {
    plot::render(p, mnt / "fig.png");  // no batch open: drawn now
    FAIL() << "no error";
  } catch (const propopt::OutputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("cannot draw " + (mnt / "fig.png").string()), std::string::npos) << message;
    EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(mnt / "fig.png"));
}
