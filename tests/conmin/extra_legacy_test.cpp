// The port against extra legacy traces (tests/conmin/extra-legacy/, see its README): linear
// constraints, NSCAL < 0 scaling, LINOBJ, infeasible starts, bounds-only and angle problems,
// NFEASCT and ITMAX terminations. Every request must come at the legacy x (relative 1e-10; the
// port gives 0) and the run must end at the legacy design after the legacy number of iterations.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "legacy_case.hpp"

namespace {

std::string extra_dir() { return std::string(PROPOPT_SOURCE_DIR) + "/tests/conmin/extra-legacy"; }

nlohmann::json cases_json() {
  std::ifstream in(extra_dir() + "/cases.json");
  return nlohmann::json::parse(in);
}

// The driver's analytic constraint gradients (NFDG = 1), row-major NCON x NDV.
std::vector<double> jacobian(int problem, const std::vector<double>& x) {
  switch (problem) {
    case 1:
      return {-1, 0.1};
    case 3:
    case 11:
      return conmin_test::constraint_jacobian("manual_ex2", x);
    case 5:
      return {std::cos(x[0]), -0.5 * std::sin(x[1])};
    case 6:
      return {1, 2, 2, -1, -2, -2};
    case 7:
      return {1. / 3., 1. / 3., 2. / 3., 2 * x[0], 2 * x[1], 0};
    case 8:
      return {1, 1, 1, -1};
    case 10:
      return {1, 2 * x[1], -1, 0};
    default:
      return {};
  }
}

class ExtraLegacy : public ::testing::TestWithParam<std::string> {};

TEST_P(ExtraLegacy, SameCallsAndFinalDesign) {
  const auto all = cases_json();
  nlohmann::json c;
  for (const auto& item : all.at("cases"))
    if (item.at("name") == GetParam()) c = item;
  ASSERT_FALSE(c.is_null());
  conmin_test::LegacyCase lc;
  lc.name = GetParam();
  lc.setup.ndv = c.at("ndv");
  lc.setup.ncon = c.at("ncon");
  lc.setup.x0 = c.at("x0").get<std::vector<double>>();
  if (c.contains("lower")) {
    lc.setup.lower = c.at("lower").get<std::vector<double>>();
    lc.setup.upper = c.at("upper").get<std::vector<double>>();
  }
  lc.setup.isc = c.at("isc").get<std::vector<int>>();
  lc.options.nfdg = c.at("nfdg");
  lc.options.nscal = c.at("nscal");
  lc.options.itmax = c.at("itmax");
  if (c.contains("linobj")) lc.options.linobj = c.at("linobj");
  if (lc.options.nscal < 0)
    lc.options.scal = c.contains("scal") ? c.at("scal").get<std::vector<double>>()
                                         : std::vector<double>(lc.setup.x0.size(), 1.0);
  for (const auto& [key, value] : all.at("dimensions").items())
    conmin::set_by_name(lc.options, key, value.get<double>());
  if (c.at("build") == "promoted") lc.options.constants = conmin::Constants::double_literals;
  conmin_test::read_trace(lc, extra_dir() + "/" + lc.name, false);
  const int problem = c.at("problem");
  const auto res =
      conmin_test::replay(lc, 1e-10, nullptr, 0,
                          [problem](const std::vector<double>& x) { return jacobian(problem, x); });
  EXPECT_EQ(res.first_mismatch, "");
  EXPECT_EQ(res.matched_calls, lc.calls.size());
  EXPECT_EQ(res.iterations, c.at("iterations").get<int>());
  const auto fx = c.at("final_x").get<std::vector<double>>();
  for (std::size_t i = 0; i < fx.size(); ++i)
    EXPECT_NEAR(res.x[i], fx[i], 1e-10 * std::max(1.0, std::abs(fx[i])));
  EXPECT_NEAR(res.obj, c.at("final_obj").get<double>(), 1e-10 * std::max(1.0, std::abs(res.obj)));
}

std::vector<std::string> names() {
  std::vector<std::string> out;
  const auto all = cases_json();  // keep the document alive through the loop
  for (const auto& c : all.at("cases")) out.push_back(c.at("name"));
  return out;
}

INSTANTIATE_TEST_SUITE_P(Cases, ExtraLegacy, ::testing::ValuesIn(names()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param;
                         });

}  // namespace
