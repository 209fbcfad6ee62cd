// propopt bem: the output files of a good case, and exit code 2 with no output for bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.hpp"

namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("propopt_bem_cli_" + name);
  fs::remove_all(d);
  return d;
}

std::string first_line(const fs::path& f) {
  std::ifstream in(f);
  std::string line;
  std::getline(in, line);
  return line;
}

}  // namespace

TEST(CliBem, ProxyCaseWritesPerformanceAndStations) {
  const fs::path out = fresh_dir("good");
  const fs::path c = fs::path(PROPOPT_SOURCE_DIR) / "reference" / "cases" / "proxy_5868-9_beta25.json";
  ASSERT_EQ(run_propopt("bem \"" + c.string() + "\" --out \"" + out.string() + "\" --no-plot"), 0);
  EXPECT_EQ(first_line(out / "performance.csv").rfind("J,CT,CP,eta", 0), 0u);
  // 20 J values x 19 elements + header
  std::ifstream s(out / "stations.csv");
  int lines = 0;
  for (std::string l; std::getline(s, l);) ++lines;
  EXPECT_EQ(lines, 1 + 20 * 19);
  fs::remove_all(out);
}

TEST(CliBem, NegativeChordExitsTwoAndWritesNothing) {
  const fs::path out = fresh_dir("bad");
  const fs::path c = fs::temp_directory_path() / "propopt_bem_bad_case.json";
  {
    std::ofstream f(c);
    f << R"({"propeller": {"diameter": 3.0, "blades": 2, "hub_radius_over_R": 0.2,
              "stations": [{"r_over_R": 0.2, "chord_over_D": -0.05, "beta_deg": 38.2, "t_over_c": 0.12},
                           {"r_over_R": 1.0, "chord_over_D": 0.03, "beta_deg": 12.0, "t_over_c": 0.08}]},
            "airfoil": {"model": "linear", "cl_alpha_per_rad": 5.654867, "alpha0_deg": -5.0, "cl_max": 1.2,
                        "cl_min": -1.2, "cd0": 0.008, "cl_at_cd0": 0.3, "cd2": 0.01},
            "operating": {"rpm": 1000, "J": [0.3]}})";
  }
  EXPECT_EQ(run_propopt("bem \"" + c.string() + "\" --out \"" + out.string() + "\""), 2);
  EXPECT_FALSE(fs::exists(out / "performance.csv"));
  EXPECT_FALSE(fs::exists(out / "stations.csv"));
  fs::remove(c);
}

TEST(CliBem, MissingCaseFileExitsTwo) {
  EXPECT_EQ(run_propopt("bem /nonexistent/case.json --out " + fresh_dir("none").string()), 2);
}
