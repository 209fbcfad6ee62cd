// Design constraints of `propopt optimize`: the case-file list and the flags read into
// typed constraints with CONMIN's normalisation g <= 0, bad input named with its allowed range,
// and the failure indices of one ply under a known stress state against a hand computation.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "fem/laminate.hpp"
#include "propopt/base/errors.hpp"
#include "propopt/case_formats/design_constraints.hpp"

namespace {

using nlohmann::json;
using propopt::ConstraintKind;
using propopt::DesignConstraint;

// The message of the InputError `read` throws; "(no error)" if it throws none.
std::string input_error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const propopt::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string input_error(const json& block) {
  return input_error_of([&] { propopt::read_design_constraints(block); });
}

std::string input_error(const propopt::ConstraintFlags& flags) {
  return input_error_of([&] { propopt::constraints_from_flags(flags); });
}

TEST(DesignConstraints, EveryTypeIsReadWithItsBound) {
  const auto cs = propopt::read_design_constraints(json::parse(R"({"constraints": [
      {"type": "tsai_wu", "safety_factor": 1.5}, {"type": "max_stress"},
      {"type": "tip_deflection", "max_m": 0.05}, {"type": "thrust", "min_CT": "metal"},
      {"type": "thrust", "min_CT": 0.04}, {"type": "frequency", "margin": 0.2, "per_rev": 2}]})"));
  ASSERT_EQ(cs.size(), 6u);
  EXPECT_EQ(cs[0].kind, ConstraintKind::tsai_wu);
  EXPECT_EQ(cs[0].safety_factor, 1.5);
  EXPECT_EQ(cs[1].safety_factor, 1.0);  // the default: index <= 1
  EXPECT_EQ(cs[2].max_deflection_m, 0.05);
  EXPECT_TRUE(cs[3].min_CT_is_metal);
  EXPECT_EQ(*cs[4].min_CT, 0.04);
  EXPECT_EQ(cs[5].per_rev, 2);
  EXPECT_EQ(cs[5].source, "optimization.constraints[5]");
  EXPECT_TRUE(propopt::read_design_constraints(json::parse(R"({"conmin": {}})")).empty());
}

// g as CONMIN expects it: FI SF - 1, |w|/w_max - 1, 1 - C_T/C_T,min, 1 - f1/((1+m) k B n).
TEST(DesignConstraints, NormalisedToOrderOneWithFeasibleNegative) {
  auto cs = propopt::read_design_constraints(json::parse(R"({"constraints": [
      {"type": "tsai_wu", "safety_factor": 1.5}, {"type": "tip_deflection", "max_m": 0.05},
      {"type": "thrust", "min_CT": "metal"}, {"type": "frequency", "margin": 0.1, "per_rev": 1}]})"));
  propopt::resolve_bounds(cs, 0.05, 2, 1000.0);  // B n = 2 x 1000/60 = 33.33 Hz
  EXPECT_DOUBLE_EQ(*cs[2].min_CT, 0.05);
  EXPECT_NEAR(cs[3].required_hz, 1.1 * 2 * 1000.0 / 60.0, 1e-12);
  propopt::DesignResponses r;
  r.tsai_wu = 0.5;
  r.tip_deflection_m = -0.04;
  r.CT = 0.055;
  r.first_frequency_hz = 44.0;
  EXPECT_NEAR(propopt::normalized_g(cs[0], r), 0.5 * 1.5 - 1.0, 1e-15);
  EXPECT_NEAR(propopt::normalized_g(cs[1], r), 0.04 / 0.05 - 1.0, 1e-15);  // the magnitude counts
  EXPECT_NEAR(propopt::normalized_g(cs[2], r), 1.0 - 0.055 / 0.05, 1e-15);
  EXPECT_NEAR(propopt::normalized_g(cs[3], r), 1.0 - 44.0 / (1.1 * 2000.0 / 60.0), 1e-15);
  r.tsai_wu = 0.7;  // above 1/1.5: infeasible
  EXPECT_GT(propopt::normalized_g(cs[0], r), 0.0);
}

struct BadConstraint {
  const char* name;
  const char* block;
  const char* message;
};
class DesignConstraintsBadInput : public ::testing::TestWithParam<BadConstraint> {};

TEST_P(DesignConstraintsBadInput, NamesTheFieldAndTheRange) {
  const std::string m = input_error(json::parse(GetParam().block));
  EXPECT_NE(m.find(GetParam().message), std::string::npos) << m;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, DesignConstraintsBadInput,
    ::testing::Values(
        BadConstraint{"unknown_type", R"({"constraints": [{"type": "buckling"}]})",
                      "optimization.constraints[0].type \"buckling\" is not a known constraint type (allowed: tsai_wu, "
                      "max_stress, tip_deflection, thrust, frequency)"},
        BadConstraint{"no_type", R"({"constraints": [{"safety_factor": 2}]})", "optimization.constraints[0].type is required"},
        BadConstraint{"not_a_list", R"({"constraints": {"type": "thrust"}})", "optimization.constraints must be a list"},
        BadConstraint{"zero_safety_factor", R"({"constraints": [{"type": "tsai_wu", "safety_factor": 0}]})",
                      "optimization.constraints[0].safety_factor must be in (0, 100]"},
        BadConstraint{"negative_safety_factor", R"({"constraints": [{"type": "max_stress", "safety_factor": -1.5}]})",
                      "optimization.constraints[0].safety_factor must be in (0, 100]"},
        BadConstraint{"negative_deflection", R"({"constraints": [{"type": "tip_deflection", "max_m": -0.1}]})",
                      "optimization.constraints[0].max_m must be in [1e-06, 100] metres"},
        BadConstraint{"no_deflection", R"({"constraints": [{"type": "tip_deflection"}]})",
                      "optimization.constraints[0].max_m is required"},
        BadConstraint{"CT_word", R"({"constraints": [{"type": "thrust", "min_CT": "steel"}]})",
                      "optimization.constraints[0].min_CT must be a C_T in [1e-06, 10] or \"metal\""},
        BadConstraint{"CT_negative", R"({"constraints": [{"type": "thrust", "min_CT": -0.02}]})",
                      "optimization.constraints[0].min_CT must be a C_T in [1e-06, 10]"},
        // A subnormal bound (5e-324) was accepted and made its constraint infinite (exit 3, no reason).
        BadConstraint{"CT_subnormal", R"({"constraints": [{"type": "thrust", "min_CT": 5e-324}]})",
                      "optimization.constraints[0].min_CT must be a C_T in [1e-06, 10] or \"metal\" (got 4.94066e-324)"},
        BadConstraint{"deflection_subnormal", R"({"constraints": [{"type": "tip_deflection", "max_m": 5e-324}]})",
                      "optimization.constraints[0].max_m must be in [1e-06, 100] metres (got 4.94066e-324)"},
        BadConstraint{"margin", R"({"constraints": [{"type": "frequency", "margin": -0.1}]})",
                      "optimization.constraints[0].margin must be in [0, 10]"},
        BadConstraint{"per_rev", R"({"constraints": [{"type": "frequency", "per_rev": 1.5}]})",
                      "optimization.constraints[0].per_rev must be an integer in 1..20"},
        BadConstraint{"wrong_key", R"({"constraints": [{"type": "thrust", "min_CT": 0.1, "max_m": 1}]})",
                      "unknown key optimization.constraints[0].max_m for a constraint of type thrust"}),
    [](const ::testing::TestParamInfo<BadConstraint>& p) { return std::string(p.param.name); });

TEST(DesignConstraints, FlagsHaveTheSameRangesAndNameTheFlag) {
  propopt::ConstraintFlags f;
  f.tsai_wu_sf = 1.5;
  f.min_CT = "metal";
  const auto cs = propopt::constraints_from_flags(f);
  ASSERT_EQ(cs.size(), 2u);
  EXPECT_EQ(cs[0].source, "--tsai-wu-sf");
  EXPECT_TRUE(cs[1].min_CT_is_metal);
  propopt::ConstraintFlags bad;
  bad.tsai_wu_sf = 0.0;
  EXPECT_NE(input_error(bad).find("--tsai-wu-sf must be in (0, 100]"), std::string::npos) << input_error(bad);
  bad = {};
  bad.max_tip_deflection_m = -0.01;
  EXPECT_NE(input_error(bad).find("--max-tip-deflection must be in [1e-06, 100] metres"), std::string::npos) << input_error(bad);
  bad = {};
  bad.min_CT = "0.05x";
  EXPECT_NE(input_error(bad).find("--min-CT must be a C_T in [1e-06, 10] or \"metal\""), std::string::npos) << input_error(bad);
  bad = {};
  bad.per_rev = 2;
  EXPECT_NE(input_error(bad).find("--per-rev needs --frequency-margin"), std::string::npos) << input_error(bad);
}

TEST(DesignConstraints, MissingStrengthsOrDensityIsNamed) {
  const auto cs = propopt::read_design_constraints(json::parse(R"({"constraints": [{"type": "tsai_wu"}]})"));
  try {
    propopt::check_case_supports(cs, false, true);
    FAIL() << "expected InputError";
  } catch (const propopt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs material.strengths {Xt, Xc, Yt, Yc, S12}"), std::string::npos) << e.what();
  }
  const auto fr = propopt::read_design_constraints(json::parse(R"({"constraints": [{"type": "frequency"}]})"));
  try {
    propopt::check_case_supports(fr, true, false);
    FAIL() << "expected InputError";
  } catch (const propopt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs material.density in the case (kg/m^3, > 0)"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(propopt::check_case_supports(fr, false, true));  // a frequency needs no strengths
}

// One 30 deg ply of T300/5208 (Tsai & Hahn 1980: Xt = Xc = 1500, Yt = 40, Yc = 246, S12 = 68 MPa)
// under sigma_xx = 100 MPa alone. By hand: sigma_1 = 100 cos^2 30 = 75, sigma_2 = 100 sin^2 30 = 25,
// tau_12 = -100 sin 30 cos 30 = -43.301 MPa; F1 = 0, F2 = 1/40 - 1/246, F11 = 1/1500^2,
// F22 = 1/(40 x 246), F66 = 1/68^2, F12 = -1/2 sqrt(F11 F22): Tsai-Wu
// FI = F2 25 + F11 75^2 + F22 25^2 + F66 43.301^2 + 2 F12 75 x 25 = 0.98228; max stress
// max(75/1500, 25/40, 43.301/68) = 0.63678 (the shear).
TEST(PlyFailureIndex, SinglePlyUnderUniaxialStressMatchesTheHandComputation) {
  fem::Material m{153e9, 10.9e9, 5.9e9, 5.9e9, 3.89e9, 0.3, fem::Strengths{1500e6, 1500e6, 40e6, 246e6, 68e6}};
  const fem::Layup ply{{30.0}, {}};
  // The membrane strain of sigma = (100 MPa, 0, 0) in plate axes: eps = Q-bar^-1 sigma.
  fem::GeneralizedStrains e;
  e.membrane = fem::rotated_reduced_stiffness(m, 30.0).inverse() * Eigen::Vector3d(100e6, 0, 0);
  const auto st = fem::ply_state(m, ply, 1e-3, e, 0.0);
  EXPECT_NEAR(st.stress_12(0), 75e6, 1e-3);
  EXPECT_NEAR(st.stress_12(1), 25e6, 1e-3);
  EXPECT_NEAR(st.stress_12(2), -43.30127019e6, 1e-1);
  ASSERT_TRUE(st.tsai_wu.has_value());
  EXPECT_NEAR(*st.tsai_wu, 0.9822821, 1e-6);
  EXPECT_NEAR(fem::max_stress_index(*m.strengths, st.stress_12), 0.6367834, 1e-6);
}

}  // namespace
