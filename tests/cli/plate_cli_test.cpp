// `propopt plate CASE.json --out DIR`: the README example, the physics through the command line
// (a Timoshenko beam and a Navier plate), and bad input (exit code 2, the key named, no output).
#include <gtest/gtest.h>

#include <unistd.h>

#include <functional>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The example case of the README ("propopt plate").
json example_case() {
  return json::parse(R"({
    "geometry": {"length": 1.0, "width": 0.1, "thickness": 0.004},
    "material": {"E11": 153e9, "E22": 10.9e9, "G12": 5.9e9, "G13": 5.9e9, "G23": 3.759e9, "nu12": 0.3},
    "layup": [0, 90, 22.5, 22.5, 90, 0],
    "boundary": "clamped-root",
    "load": {"pressure": 10.0},
    "mesh": {"span_elements": 40, "chord_elements": 4} })");
}

class PlateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("propopt_plate_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  legacy::CliResult solve_plate(const json& c, const std::string& options = "") {
    std::ofstream(dir_ / "case.json") << c.dump();
    return legacy::run_propopt("plate " + (dir_ / "case.json").string() + " --out " + (dir_ / "out").string() + options);
  }
  json result() const { return json::parse(std::ifstream(dir_ / "out" / "result.json")); }
  bool has_result() const { return fs::exists(dir_ / "out" / "result.json"); }

  fs::path dir_;
};

TEST_F(PlateCli, ExampleCaseWritesEveryResultField) {
  const auto r = solve_plate(example_case());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = result();
  for (const char* key : {"w_tip_mid", "w_tip_y0", "w_tip_yB", "tip_twist_rad", "w_center", "w_max"})
    ASSERT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["tip_twist_rad"].get<double>(), (j["w_tip_yB"].get<double>() - j["w_tip_y0"].get<double>()) / 0.1, 1e-15);
  EXPECT_GT(j["w_tip_mid"].get<double>(), 0.0);  // positive pressure pushes toward +z
  EXPECT_NE(j["tip_twist_rad"].get<double>(), 0.0);  // 22.5-degree plies couple bending and twisting
  EXPECT_NEAR(j["w_max"].get<double>(), std::max(j["w_tip_y0"].get<double>(), j["w_tip_yB"].get<double>()), 1e-12);
}

// Isotropic, nu = 0, tip line load F: w = F L^3/(3 E I) + F L/(5/6 G B h) (Timoshenko beam).
TEST_F(PlateCli, IsotropicTipLoadMatchesTimoshenkoBeam) {
  auto c = example_case();
  c["material"] = {{"E", 70e9}, {"nu", 0.0}};
  c.erase("layup");
  c["load"] = {{"tip_line_load", 2.0}};
  const auto r = solve_plate(c);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double I = 0.1 * 0.004 * 0.004 * 0.004 / 12.0;
  const double beam = 2.0 / (3.0 * 70e9 * I) + 2.0 / (5.0 / 6.0 * 35e9 * 0.1 * 0.004);
  EXPECT_NEAR(result()["w_tip_mid"].get<double>() / beam, 1.0, 0.005);
  EXPECT_NEAR(result()["tip_twist_rad"].get<double>(), 0.0, 1e-9 * beam / 0.1);  // round-off only
}

// Simply supported [0/90/90/0] square, a/h = 10, sinusoidal load (Pagano material, E2 = 1 GPa):
// wbar = 100 w E2 h^3/(q0 a^4) = 0.66271 (reference/fe-benchmarks/navier_fsdt.csv).
TEST_F(PlateCli, SimplySupportedCrossPlyMatchesNavier) {
  const json c = json::parse(R"({
    "geometry": {"length": 1.0, "width": 1.0, "thickness": 0.1},
    "material": {"E11": 25e9, "E22": 1e9, "G12": 0.5e9, "G13": 0.5e9, "G23": 0.2e9, "nu12": 0.25},
    "layup": [0, 90, 90, 0], "boundary": "simply-supported-ss1",
    "load": {"sinusoidal_pressure": 1000.0}, "mesh": {"span_elements": 8, "chord_elements": 8} })");
  const auto r = solve_plate(c);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double wbar = 100.0 * result()["w_center"].get<double>() * 1e9 * 1e-3 / 1000.0;
  EXPECT_NEAR(wbar / 0.66271, 1.0, 0.005);
}

// Tapered thickness {"root", "tip"}: thicker root, so less deflection than a uniform tip thickness.
TEST_F(PlateCli, TaperedThicknessIsAccepted) {
  auto c = example_case();
  c["geometry"]["thickness"] = {{"root", 0.006}, {"tip", 0.002}};
  ASSERT_EQ(solve_plate(c).exit_code, 0);
  const double tapered = result()["w_tip_mid"].get<double>();
  c["geometry"]["thickness"] = 0.002;
  ASSERT_EQ(solve_plate(c).exit_code, 0);
  EXPECT_LT(tapered, result()["w_tip_mid"].get<double>());
  EXPECT_GT(tapered, 0.0);
}

struct BadCase {
  const char* description;
  std::function<void(json&)> edit;
  const char* named;
};

TEST_F(PlateCli, BadInputIsExitTwoNamingTheKeyWithNoOutput) {
  const std::vector<BadCase> cases = {
      {"unknown top-level key", [](json& c) { c["colour"] = "red"; }, "colour"},
      {"unknown nested key", [](json& c) { c["geometry"]["depth"] = 1.0; }, "geometry.depth"},
      {"missing width", [](json& c) { c["geometry"].erase("width"); }, "geometry.width"},
      {"missing load", [](json& c) { c.erase("load"); }, "load"},
      {"missing layup", [](json& c) { c.erase("layup"); }, "layup"},
      {"negative thickness", [](json& c) { c["geometry"]["thickness"] = -0.004; }, "geometry.thickness"},
      {"zero modulus", [](json& c) { c["material"]["G23"] = 0.0; }, "material.G23"},
      {"angle not a number", [](json& c) { c["layup"][2] = "22.5"; }, "layup[2]"},
      {"unknown boundary", [](json& c) { c["boundary"] = "clamped"; }, "boundary"},
      {"two loads", [](json& c) { c["load"]["tip_line_load"] = 1.0; }, "load"},
      {"zero elements", [](json& c) { c["mesh"]["span_elements"] = 0; }, "mesh.span_elements"},
      {"tip thickness missing", [](json& c) { c["geometry"]["thickness"] = {{"root", 0.004}}; }, "geometry.thickness.tip"},
  };
  for (const auto& bad : cases) {
    auto c = example_case();
    bad.edit(c);
    const auto r = solve_plate(c);
    EXPECT_EQ(r.exit_code, 2) << bad.description << ": " << r.output;
    EXPECT_NE(r.output.find(bad.named), std::string::npos) << bad.description << ": " << r.output;
    EXPECT_FALSE(has_result()) << bad.description;
  }
}

TEST_F(PlateCli, NotJsonIsExitTwo) {
  std::ofstream(dir_ / "case.json") << "{ not json";
  const auto r = legacy::run_propopt("plate " + (dir_ / "case.json").string() + " --out " + (dir_ / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(has_result());
}

// --modes N: an aluminium strip (nu = 0, L = 1 m, b = 0.1 m, h = 4 mm) whose first frequency is
// the Euler-Bernoulli cantilever's f1 = 1.875104^2/(2 pi L^2) sqrt(E h^2/(12 rho)); the static
// fields stay those of the run without --modes; modes.csv holds every mode at every node.
TEST_F(PlateCli, ModesWriteFrequenciesAndShapes) {
  auto c = example_case();
  c["material"] = {{"E", 70e9}, {"nu", 0.0}, {"density", 2700.0}};
  c.erase("layup");
  ASSERT_EQ(solve_plate(c).exit_code, 0);
  const json static_only = result();
  EXPECT_FALSE(static_only.contains("frequencies_hz"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "modes.csv"));
  const auto r = solve_plate(c, " --modes 4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json j = result();
  for (const char* key : {"w_tip_mid", "w_tip_y0", "w_tip_yB", "tip_twist_rad", "w_center", "w_max"})
    EXPECT_EQ(j[key], static_only[key]) << key;
  ASSERT_EQ(j["frequencies_hz"].size(), 4u);
  const double beam = 1.875104068711961 * 1.875104068711961 / (2.0 * std::numbers::pi) * std::sqrt(70e9 * 0.004 * 0.004 / (12.0 * 2700.0));
  EXPECT_NEAR(j["frequencies_hz"][0].get<double>() / beam, 1.0, 0.01);
  EXPECT_EQ(j["modes"][0]["kind"], "bending");
  EXPECT_EQ(j["modes"][0]["frequency_hz"], j["frequencies_hz"][0]);
  std::ifstream csv(dir_ / "out" / "modes.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "mode,node,x,y,u,v,w,phi_x,phi_y");
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 4 * 81 * 9);  // 4 modes, (2 x 40 + 1) x (2 x 4 + 1) nodes
}

TEST_F(PlateCli, ModesBadInputIsExitTwoNamingTheField) {
  auto c = example_case();
  auto r = solve_plate(c, " --modes 3");  // no density
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("material.density"), std::string::npos) << r.output;
  EXPECT_FALSE(has_result());
  c["material"]["density"] = -1.0;
  r = solve_plate(c, " --modes 3");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("material.density"), std::string::npos) << r.output;
  c["material"]["density"] = 1550.0;
  for (const char* bad : {" --modes 0", " --modes 100000", " --modes two"}) {
    r = solve_plate(c, bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--modes"), std::string::npos) << bad << ": " << r.output;
    EXPECT_FALSE(has_result()) << bad;
  }
  c["mesh"] = {{"span_elements", 1}, {"chord_elements", 1}};  // 45 - 15 = 30 free DOF
  r = solve_plate(c, " --modes 31");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--modes"), std::string::npos) << r.output;
  EXPECT_FALSE(has_result());
}

}  // namespace
