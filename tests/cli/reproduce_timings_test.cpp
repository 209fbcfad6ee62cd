// propopt reproduce --timings: where the wall time went, per variant and phase, on the
// terminal and in DIR/timings.json; report.md does not mention it; the images drawn by the batch
// leave no temporary in the output folder.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli_run.hpp"

namespace fs = std::filesystem;

// A reduced reproduction: the proxy, Table 2 only (three optimizations and their landscape images).
TEST(ReproduceTimings, EveryPhaseOfTheRunIsTimedAndTheFiguresLeaveNoTemporary) {
  legacy::TempDir tmp("timings");
  const fs::path out = tmp / "run";
  const auto r = legacy::run_propopt("reproduce --variants proxy --tables 2 --no-sweep --grid 5 --no-constrained "
                                     "--threads 1 --quiet --timings --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("reproduce: timings (s wall)"), std::string::npos) << r.output;
  std::ifstream in(out / "timings.json");
  const auto j = nlohmann::json::parse(in);
  std::set<std::string> phases;
  for (const auto& p : j["phases"]) {
    EXPECT_GE(p["seconds"].get<double>(), 0.0);
    phases.insert(p["variant"].get<std::string>() + "|" + p["phase"].get<std::string>());
  }
  for (const char* expected : {"proxy|calibration", "proxy|landscape Table 2", "proxy|optimizations (3)",
                               "proxy|score and identifiability probes", "|writing (files, figure data and scripts)",
                               "|figures (3 images, 1 gnuplot process)", "|total"})
    EXPECT_TRUE(phases.count(expected)) << expected;
  std::ifstream report(out / "report.md");
  const std::string md((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_EQ(md.find("timings"), std::string::npos);
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {  // the images need gnuplot
    for (const char* png : {"landscape_2_max-CT.png", "landscape_2_min-CP.png", "landscape_2_max-eta.png"}) {
      EXPECT_TRUE(fs::exists(out / png)) << png;
    }
  }
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    EXPECT_NE(e.path().filename().string().front(), '.') << "temporary left: " << e.path();
  }
}
