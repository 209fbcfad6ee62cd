// The optimizer's own unknowns as settings (optimize_settings_edit.hpp): each kind of key edits
// what the case file's "optimization" block gives, with the reader's validation and messages.
#include <gtest/gtest.h>

#include <functional>

#include "input_error_message.hpp"
#include "propopt/base/errors.hpp"
#include "propopt/case_formats/optimize_settings.hpp"
#include "propopt/case_formats/optimize_settings_edit.hpp"

namespace propopt {
namespace {

using io_test::message_of;

// Every member the edits can reach, compared (the whole struct has no operator==).
void expect_same(const OptimizationSettings& a, const OptimizationSettings& b) {
  for (const auto& name : conmin::option_names())
    EXPECT_EQ(conmin::get_by_name(a.conmin, name), conmin::get_by_name(b.conmin, name)) << name;
  EXPECT_EQ(a.start_deg, b.start_deg);
  EXPECT_EQ(a.start_every_deg, b.start_every_deg);
  EXPECT_EQ(a.formulation.objective_scale, b.formulation.objective_scale);
  EXPECT_EQ(a.formulation.angle_unit, b.formulation.angle_unit);
  EXPECT_EQ(a.report_iprint, b.report_iprint);
  EXPECT_EQ(a.fd_threads, b.fd_threads);
  EXPECT_EQ(a.constraints.size(), b.constraints.size());
}

OptimizationSettings applied(const std::vector<CaseSetting>& settings) {
  OptimizationSettings s;
  for (const auto& setting : settings) apply_optimization_setting(s, setting);
  return s;
}

TEST(OptimizationSettingKeys, TheSeventeenConminControlsTheStartTheUnitAndTheScale) {
  const std::vector<std::string> want = {
      "optimization.conmin.DELFUN", "optimization.conmin.DABFUN", "optimization.conmin.FDCH",
      "optimization.conmin.FDCHM",  "optimization.conmin.CT",     "optimization.conmin.CTMIN",
      "optimization.conmin.CTL",    "optimization.conmin.CTLMIN", "optimization.conmin.ALPHAX",
      "optimization.conmin.ABOBJ1", "optimization.conmin.THETA",  "optimization.conmin.PHI",
      "optimization.conmin.NSCAL",  "optimization.conmin.LINOBJ", "optimization.conmin.ITMAX",
      "optimization.conmin.ITRM",   "optimization.conmin.ICNDIR", "optimization.start_deg",
      "optimization.angle_unit",    "optimization.objective_scale"};
  EXPECT_EQ(editable_optimization_keys(), want);
}

// Applying a value gives the struct that reading the same value from a case file's block gives.
TEST(OptimizationSettingEdit, EachKindOfKeyEqualsReadingItFromTheCaseFile) {
  expect_same(applied({{"optimization.conmin.ITMAX", 40.0}, {"optimization.conmin.DELFUN", 1e-5},
                       {"optimization.conmin.FDCHM", 0.001}, {"optimization.conmin.NSCAL", -1.0}}),
              read_optimization_settings(
                  {{"conmin", {{"ITMAX", 40}, {"DELFUN", 1e-5}, {"FDCHM", 0.001}, {"NSCAL", -1}}}}));
  expect_same(applied({{"optimization.start_deg", 22.5}}), read_optimization_settings({{"start_deg", 22.5}}));
  expect_same(applied({{"optimization.angle_unit", std::string("rad")}}),
              read_optimization_settings({{"angle_unit", "rad"}}));
  expect_same(applied({{"optimization.objective_scale", 100.0}}), read_optimization_settings({{"objective_scale", 100}}));
  const OptimizationSettings s = applied({{"optimization.conmin.ITMAX", 40.0}, {"optimization.start_deg", 22.5},
                                          {"optimization.angle_unit", std::string("rad")},
                                          {"optimization.objective_scale", 100.0}});
  EXPECT_EQ(s.conmin.itmax, 40);
  EXPECT_EQ(start_angles(s, 2), (std::vector<double>{22.5, 22.5}));
  EXPECT_EQ(s.formulation.angle_unit, AngleUnit::radians);
  EXPECT_EQ(s.formulation.objective_scale, 100.0);
}

TEST(OptimizationSettingEdit, ValuesReadBackAsTheyWereSet) {
  OptimizationSettings s;
  EXPECT_EQ(std::get<double>(optimization_setting_of(s, "optimization.conmin.FDCH")), 0.0);  // CONMIN's default
  EXPECT_EQ(std::get<double>(optimization_setting_of(s, "optimization.start_deg")), kDefaultStartDeg);
  EXPECT_EQ(std::get<std::string>(optimization_setting_of(s, "optimization.angle_unit")), "deg");
  EXPECT_EQ(std::get<double>(optimization_setting_of(s, "optimization.objective_scale")), 1.0);
  for (const auto& key : editable_optimization_keys()) {
    const SettingValue v = key == "optimization.angle_unit" ? SettingValue(std::string("rad"))
                           : key == "optimization.objective_scale" ? SettingValue(3.0) : SettingValue(7.0);
    apply_optimization_setting(s, {key, v});
    EXPECT_EQ(optimization_setting_of(s, key), v) << key;
  }
  s.start_deg = {10.0, -20.0};  // a case file's list of different angles is not one setting
  EXPECT_EQ(message_of([&] { (void)optimization_setting_of(s, "optimization.start_deg"); }),
            "optimization.start_deg is a list of different angles, not one setting");
  apply_optimization_setting(s, {"optimization.start_deg", -5.0});  // one number replaces the list
  EXPECT_EQ(start_angles(s, 2), (std::vector<double>{-5.0, -5.0}));
  EXPECT_EQ(to_json(s).at("start_deg"), -5.0);  // result.json records it as the case file gives it
  EXPECT_EQ(to_json(OptimizationSettings{}).at("start_deg"), nlohmann::json::array());  // the default as before
}

TEST(OptimizationSettingEdit, UnknownKeysAndBadValuesNameTheKeyAndTheRange) {
  OptimizationSettings s;
  const auto error = [&](const std::string& key, const SettingValue& v) {
    return message_of([&] { apply_optimization_setting(s, {key, v}); });
  };
  EXPECT_NE(error("optimization.conmin.NFDG", 1.0).find("optimization setting 'optimization.conmin.NFDG' cannot be edited "
                                                        "(editable: optimization.conmin.DELFUN, "),
            std::string::npos);
  EXPECT_NE(error("optimization.report_iprint", 2.0).find("cannot be edited"), std::string::npos);
  EXPECT_NE(message_of([&] { (void)optimization_setting_of(s, "optimization.conmin.ITMAXX"); }).find("cannot be edited"),
            std::string::npos);
  EXPECT_EQ(error("optimization.conmin.ITMAX", 1.5),
            "optimization.conmin.ITMAX: option ITMAX must be an integer in [-1e9, 1e9], got 1.5");
  EXPECT_EQ(error("optimization.start_deg", 95.0), "optimization.start_deg must be in [-90, 90] (got 95)");
  EXPECT_EQ(error("optimization.angle_unit", std::string("grad")),
            "optimization.angle_unit must be one of deg, rad (got \"grad\")");
  EXPECT_EQ(error("optimization.objective_scale", 0.0), "optimization.objective_scale must be > 0 (got 0)");
  EXPECT_NE(error("optimization.objective_scale", true).find("optimization.objective_scale"), std::string::npos);
  // The reader's messages for the same values, word for word.
  EXPECT_EQ(message_of([] { (void)read_optimization_settings({{"start_deg", 95}}); }),
            "optimization.start_deg must be in [-90, 90] (got 95)");
  EXPECT_EQ(message_of([] { (void)read_optimization_settings({{"conmin", {{"ITMAX", 1.5}}}}); }),
            "optimization.conmin.ITMAX: option ITMAX must be an integer in [-1e9, 1e9], got 1.5");
  expect_same(s, OptimizationSettings{});  // a refused edit changes nothing
}

}  // namespace
}  // namespace propopt
