// The case readers: bad input gets a propopt::InputError naming the key path and the range.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "bem_test_support.hpp"
#include "propopt/base/errors.hpp"
#include "propopt/case_formats/bem_case.hpp"

namespace {

nlohmann::json issue_case() {
  return nlohmann::json::parse(R"({
    "propeller": { "diameter": 3.0, "blades": 2, "hub_radius_over_R": 0.2,
                   "stations": [ {"r_over_R": 0.2, "chord_over_D": 0.05, "beta_deg": 38.2, "t_over_c": 0.12},
                                 {"r_over_R": 0.6, "chord_over_D": 0.07, "beta_deg": 20.0, "t_over_c": 0.10},
                                 {"r_over_R": 1.0, "chord_over_D": 0.03, "beta_deg": 12.0, "t_over_c": 0.08} ],
                   "beta75_deg": 15 },
    "airfoil": { "model": "linear", "cl_alpha_per_rad": 5.654867, "alpha0_deg": -5.0,
                 "cl_max": 1.2, "cl_min": -1.2, "cd0": 0.008, "cl_at_cd0": 0.3, "cd2": 0.01 },
    "operating": { "rpm": 1000, "rho": 1.225, "J": [0.3, 0.35, 0.4] },
    "analysis": { "inflow": "momentum", "tip_loss": true, "hub_loss": false, "elements": 25 } })");
}

// The message of the InputError thrown by f, or "" if none.
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const propopt::InputError& e) {
    return e.what();
  }
  return "";
}

void expect_message(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "message: '" << message << "' lacks '" << part << "'";
}

}  // namespace

TEST(CaseReader, IssueExampleReads) {
  const auto j = issue_case();
  const auto p = propopt::read_propeller(j["propeller"], ".");
  EXPECT_EQ(p.blades, 2);
  EXPECT_NEAR(p.beta_deg(0.75), 15.0, 1e-12);
  const auto op = propopt::read_operating(j["operating"]);
  EXPECT_EQ(op.J.size(), 3u);
  const auto a = propopt::read_analysis(j["analysis"]);
  EXPECT_EQ(a.elements, 25);
  const auto s = propopt::read_airfoil(j["airfoil"], ".");
  EXPECT_NEAR(s->evaluate(0.0, 0.1, 1e6).cl, 5.654867 * 5.0 * bem_test::kDeg, 1e-12);
}

TEST(CaseReader, ChordNotPositiveNamesTheStation) {
  auto j = issue_case();
  j["propeller"]["stations"][1]["chord_over_D"] = 0.0;
  expect_message(input_error([&] { propopt::read_propeller(j["propeller"], "."); }),
                 "propeller.stations[1].chord_over_D must be > 0");
}

TEST(CaseReader, StationsNotIncreasingNamesTheStation) {
  auto j = issue_case();
  j["propeller"]["stations"][2]["r_over_R"] = 0.5;
  expect_message(input_error([&] { propopt::read_propeller(j["propeller"], "."); }),
                 "propeller.stations[2].r_over_R must be greater than");
}

TEST(CaseReader, MissingKeyIsNamed) {
  auto j = issue_case();
  j["propeller"].erase("blades");
  expect_message(input_error([&] { propopt::read_propeller(j["propeller"], "."); }), "propeller.blades is missing");
  j = issue_case();
  j["airfoil"].erase("cd2");
  expect_message(input_error([&] { propopt::read_airfoil(j["airfoil"], "."); }), "airfoil.cd2 is missing");
}

TEST(CaseReader, UnknownKeyIsRejected) {
  auto j = issue_case();
  j["analysis"]["element"] = 19;
  expect_message(input_error([&] { propopt::read_analysis(j["analysis"]); }), "analysis.element is not a known key");
}

TEST(CaseReader, NonPositiveJAndRpmNameTheFieldAndRange) {
  auto j = issue_case();
  j["operating"]["J"][1] = 0.0;
  expect_message(input_error([&] { propopt::read_operating(j["operating"]); }), "operating.J[1] must be in (0, 10)");
  j = issue_case();
  j["operating"]["rpm"] = -5;
  expect_message(input_error([&] { propopt::read_operating(j["operating"]); }), "operating.rpm must be in [1, 1e+06) (got -5)");
}

TEST(CaseReader, StationsCsvWithBetaColumnReadsTheProxy) {
  const nlohmann::json j = {{"diameter", 3.048}, {"blades", 2}, {"hub_radius_over_R", 0.2},
                            {"stations_csv", "geometry.csv"}, {"beta_column", "beta_25_deg"}};
  const auto p = propopt::read_propeller(j, bem_test::proxy_dir());
  ASSERT_EQ(p.stations.size(), 17u);
  EXPECT_NEAR(p.beta_deg(0.75), 24.98, 1e-12);  // geometry.csv row r/R = 0.75
  EXPECT_NEAR(p.chord_over_D(0.5), 0.0761, 1e-12);
}

TEST(CaseReader, UnknownBetaColumnIsNamed) {
  const nlohmann::json j = {{"diameter", 3.048}, {"blades", 2}, {"hub_radius_over_R", 0.2},
                            {"stations_csv", "geometry.csv"}};
  expect_message(input_error([&] { propopt::read_propeller(j, bem_test::proxy_dir()); }), "no column 'beta_deg'");
}

TEST(CaseReader, TableWithAGapIsRejected) {
  const auto dir = std::filesystem::temp_directory_path() / "propopt_bem_gap_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "gap.csv");
    f << "t_over_c,alpha_deg,cl,cd\n0.1,0,0.3,0.01\n0.1,5,0.8,0.01\n0.2,0,0.2,0.02\n0.2,10,0.9,0.03\n";
  }
  const nlohmann::json j = {{"table", "gap.csv"}};
  expect_message(input_error([&] { propopt::read_airfoil(j, dir); }), "gap");
  std::filesystem::remove_all(dir);
}

TEST(CaseReader, ShippedProxyCasesRead) {
  for (const char* name : {"proxy_5868-9_beta15.json", "proxy_5868-9_beta25.json"}) {
    const auto c = propopt::read_bem_case(bem_test::source_dir() / "reference" / "cases" / name);
    EXPECT_EQ(c.propeller.blades, 2) << name;
    EXPECT_EQ(c.analysis.elements, 19) << name;
  }
  const auto c25 = propopt::read_bem_case(bem_test::source_dir() / "reference" / "cases" / "proxy_5868-9_beta25.json");
  EXPECT_NEAR(c25.propeller.beta_deg(0.75), 25.0, 1e-12);
}
