// The one checked JSON accessor (json_block.hpp) behind every case-file reader: the optimization
// block of a case and a CONMIN problem file reject bad values naming the field and the range of
// the one range table (input_ranges.hpp), so a range changed there changes the message too.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "conmin_lab/problem.hpp"
#include "input_error_message.hpp"
#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/case_formats/optimize_settings.hpp"
#include "propopt/formats/json_block.hpp"

namespace propopt {
namespace {

using io_test::message_of;

std::string settings_error(const nlohmann::json& block) {
  return message_of([&] { (void)read_optimization_settings(block); });
}

TEST(CheckedJson, ListsAndCountsNameTheElementAndTheRange) {
  const nlohmann::json j = {{"angles", {0.0, "x"}}, {"count", 17}, {"kids", {{{"a", 1}}, 2}}, {"ok", {{{"a", 1}}}}};
  const JsonBlock b(j, "case");
  EXPECT_EQ(message_of([&] { (void)b.number_list("angles"); }), "case.angles[1] must be a number");
  EXPECT_EQ(message_of([&] { (void)b.integer_in("count", 4, ranges::chord_elements); }),
            "case.count must be in [1, 16] (got 17)");
  EXPECT_EQ(message_of([&] { (void)b.block_list("kids"); }), "case.kids[1] must be a JSON object");
  EXPECT_EQ(b.block_list("ok").front().number("a"), 1.0);
  EXPECT_EQ(b.block_list("ok").front().where(), "case.ok[0]");
  EXPECT_EQ(b.integer_in("missing", 4, ranges::chord_elements), 4);
}

TEST(OptimizationBlock, OutOfRangeSettingsNameTheFieldAndTheTablesRange) {
  EXPECT_EQ(settings_error({{"report_iprint", 9}}),
            "optimization.report_iprint must be in " + ranges::conmin_iprint.text() + " (got 9)");
  EXPECT_EQ(settings_error({{"fd_threads", 300}}),
            "optimization.fd_threads must be in " + ranges::fd_threads.text() + " (got 300)");
  EXPECT_EQ(settings_error({{"start_deg", {0.0, "a"}}}), "optimization.start_deg[1] must be a number");
  EXPECT_EQ(settings_error({{"angle_unit", "grad"}}), "optimization.angle_unit must be one of deg, rad (got \"grad\")");
  EXPECT_EQ(settings_error({{"objective_scale", 0}}), "optimization.objective_scale must be > 0 (got 0)");
  EXPECT_NE(settings_error({{"ITMAX", 40}}).find("optimization.ITMAX is not a known key"), std::string::npos);
  EXPECT_NE(settings_error({{"conmin", {{"ITMAXX", 40}}}}).find("optimization.conmin.ITMAXX"), std::string::npos);
}

TEST(OptimizationBlock, ValidSettingsAreRead) {
  const auto s = read_optimization_settings(
      {{"conmin", {{"ITMAX", 40}}}, {"start_deg", {10.0, -20.0}}, {"angle_unit", "rad"}, {"report_iprint", 5}});
  EXPECT_EQ(s.conmin.itmax, 40);
  EXPECT_EQ(s.start_deg, (std::vector<double>{10.0, -20.0}));
  EXPECT_EQ(s.formulation.angle_unit, AngleUnit::radians);
  EXPECT_EQ(s.report_iprint, 5);
  EXPECT_EQ(message_of([&] { (void)start_angles(read_optimization_settings({{"start_deg", {95.0}}}), 1); }),
            "optimization.start_deg[0] must be in " + ranges::ply_angle_deg.text() + " (got 95)");
}

// The CONMIN manual's IPRINT 0..5 and NFDG 0..2, from the range table.
TEST(ConminProblemFile, OptionRangesAreTheTables) {
  const auto error = [](const std::string& options) {
    return message_of([&] {
      (void)parse_conmin_problem(R"J({"variables":[{"name":"a","initial":1}],"objective":{"expression":"a"},"options":)J" +
                                     options + "}",
                                 "case.json");
    });
  };
  EXPECT_NE(error(R"({"IPRINT": 6})").find("options.IPRINT: 6 is outside the allowed range [0, 5]"), std::string::npos);
  EXPECT_EQ(ranges::conmin_iprint.text(), "[0, 5]");
  EXPECT_NE(error(R"({"NFDG": -1})").find("options.NFDG: -1 is outside the allowed range [0, 2]"), std::string::npos);
  EXPECT_NE(error(R"({"ITMAX": "many"})").find("options.ITMAX must be a number"), std::string::npos);
  EXPECT_NE(message_of([] {
              (void)parse_conmin_problem(R"J({"variables":[{"name":"a","initial":1,"lower":"0"}],"objective":{"expression":"a"}})J",
                                         "case.json");
            }).find("variables[0] (a).lower must be a number"),
            std::string::npos);
}

}  // namespace
}  // namespace propopt
