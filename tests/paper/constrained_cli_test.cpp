// `propopt optimize` with design constraints through the real executable: bad input
// (an unknown constraint type in the case, an impossible bound, missing strengths or density) is
// exit 2 with the field and its range named and no output; a constrained run writes the
// constraints at the optimum, the active set and the per-iteration active constraints.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.hpp"

namespace {

// The default case with its data paths made absolute, edited by `edit`, written to tmp/case.json.
std::filesystem::path edited_case(const legacy::TempDir& tmp, const std::function<void(nlohmann::json&)>& edit) {
  auto j = legacy::default_case_with_absolute_paths();
  edit(j);
  const auto file = tmp / "case.json";
  std::ofstream(file) << j.dump(1);
  return file;
}

void with_strengths(nlohmann::json& j) {
  j["material"]["strengths"] = {{"Xt", 1500e6}, {"Xc", 1500e6}, {"Yt", 40e6}, {"Yc", 246e6}, {"S12", 68e6}};
  j["material"]["density"] = 1550;
}

struct Bad {
  const char* name;
  std::function<void(nlohmann::json&)> edit;  // of the case; null: the default case
  const char* flags;
  const char* message;
};

TEST(ConstrainedOptimizeCli, BadInputIsExitTwoNamingTheFieldWithNoOutput) {
  const std::vector<Bad> cases{
      {"unknown_type", [](nlohmann::json& j) { j["optimization"]["constraints"] = {{{"type", "buckling"}}}; }, "",
       "optimization.constraints[0].type \"buckling\" is not a known constraint type (allowed: tsai_wu, max_stress, "
       "tip_deflection, thrust, frequency)"},
      {"zero_sf_case", [](nlohmann::json& j) {
         with_strengths(j);
         j["optimization"]["constraints"] = {{{"type", "tsai_wu"}, {"safety_factor", 0}}};
       }, "", "optimization.constraints[0].safety_factor must be in (0, 100]"},
      {"zero_sf_flag", nullptr, "--tsai-wu-sf 0", "--tsai-wu-sf must be in (0, 100]"},
      {"negative_deflection", nullptr, "--max-tip-deflection -0.1", "--max-tip-deflection must be in [1e-06, 100] metres"},
      {"min_CT_word", nullptr, "--min-CT steel", "--min-CT must be a C_T in [1e-06, 10] or \"metal\""},
      {"no_strengths", nullptr, "--tsai-wu-sf 1.5", "needs material.strengths {Xt, Xc, Yt, Yc, S12}"},
      {"no_density", nullptr, "--frequency-margin 0.1", "needs material.density in the case (kg/m^3, > 0)"},
      {"bad_strength", [](nlohmann::json& j) {
         with_strengths(j);
         j["material"]["strengths"]["Yt"] = -40e6;
       }, "--tsai-wu-sf 1.5", "material.strengths.Yt must be in (0,"},
  };
  for (const auto& b : cases) {
    SCOPED_TRACE(b.name);
    const legacy::TempDir tmp(std::string("constrained-") + b.name);
    const auto out_dir = tmp / "out";
    std::string args = "optimize ";
    if (b.edit) args += edited_case(tmp, b.edit).string() + " ";
    args += "--objective min-CP --laminate \"[0/90/theta]s\" --J 0.8 --beta75 25 " + std::string(b.flags) + " --out " +
            out_dir.string();
    std::string out;
    EXPECT_EQ(run_propopt(args, &out), 2) << out;
    EXPECT_NE(out.find(b.message), std::string::npos) << out;
    EXPECT_FALSE(std::filesystem::exists(out_dir));
  }
}

// min C_P of [0/90/theta]s at Table 3's operating point subject to C_T >= the metal blade's and
// Tsai-Wu <= 1/1.5: result.json carries each constraint at the optimum, CONMIN's active set and the
// per-iteration history of active constraints; history.csv the columns g1, g2.
TEST(ConstrainedOptimizeCli, ConstrainedRunWritesConstraintsActiveSetAndHistory) {
  const legacy::TempDir tmp("constrained-run");
  const auto file = edited_case(tmp, with_strengths);
  const auto dir = tmp / "out";
  std::string out;
  ASSERT_EQ(run_propopt("optimize " + file.string() + " --objective min-CP --laminate \"[0/90/theta]s\" --J 0.8 --beta75 25 "
                "--min-CT metal --tsai-wu-sf 1.5 --out " + dir.string(), &out), 0) << out;
  std::ifstream in(dir / "result.json");
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j.at("constraints").size(), 2u);
  // The flags' constraints in the order of README's table: tsai_wu, then thrust.
  EXPECT_EQ(j.at("constraints")[0].at("type"), "tsai_wu");
  EXPECT_EQ(j.at("constraints")[1].at("type"), "thrust");
  EXPECT_EQ(j.at("constraints")[0].at("bound").get<double>(), 1.0 / 1.5);
  EXPECT_EQ(j.at("constraints")[1].at("linear"), false);
  // The metal blade's C_T is the bound of the thrust constraint.
  EXPECT_EQ(j.at("constraints")[1].at("bound").get<double>(), j.at("initial").at("CT").get<double>());
  for (const auto& c : j.at("constraints")) EXPECT_LE(c.at("g").get<double>(), 0.004) << c.dump();
  EXPECT_EQ(j.at("active_set").at("NAC").get<std::size_t>(), j.at("active_set").at("IC").size());
  ASSERT_FALSE(j.at("iterations_history").empty());
  EXPECT_TRUE(j.at("iterations_history")[0].contains("active"));
  EXPECT_EQ(j.at("settings").at("constraints").size(), 2u);
  std::ifstream h(dir / "history.csv");
  std::string header;
  std::getline(h, header);
  EXPECT_EQ(header, "call,kind,theta_deg,obj,CT,CP,eta,g1,g2,infog,iter");
}

}  // namespace
