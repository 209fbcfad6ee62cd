// The drag-shape setting "airfoil.cd_polar_k", "airfoil.cd_polar_cl0" (reference/ASSUMPTIONS.md
// "Section drag shape"): cd = cd_scale cd(table) + k (cl - cl0)^2, read from a case file, edited by
// key (case_settings.hpp) with the same result, k = 0 the table's drag bit for bit, and a value out
// of range an InputError naming the key and the range of input_ranges.hpp.
#include <gtest/gtest.h>

#include <functional>

#include "input_error_message.hpp"
#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/case_formats/bem_case.hpp"
#include "propopt/case_formats/case_file.hpp"
#include "propopt/coupling/case_settings.hpp"

namespace propopt {
namespace {

constexpr double kDeg = 0.017453292519943295;

Case read_edited(const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = read_json_file(default_case_path());
  edit(j);
  return case_from_json(j, default_case_path().parent_path());
}

using io_test::message_of;

// The section coefficients over the proxy's angles and thicknesses.
void expect_same_sections(const bem::SectionModel& a, const bem::SectionModel& b) {
  for (double alpha = -20.0; alpha <= 20.0; alpha += 1.25)
    for (double tc : {0.08, 0.12, 0.2}) {
      const auto x = a.evaluate(alpha * kDeg, tc, 1e6), y = b.evaluate(alpha * kDeg, tc, 1e6);
      EXPECT_EQ(x.cl, y.cl) << alpha;
      EXPECT_EQ(x.cd, y.cd) << alpha;
      EXPECT_EQ(x.cm, y.cm) << alpha;
    }
}

TEST(SectionDragShape, DefaultsAreNoPolarTermAndTheTablesDragBitForBit) {
  const Case c = read_edited([](nlohmann::json&) {});
  EXPECT_EQ(std::get<double>(setting_of(c, "airfoil.cd_polar_k")), 0.0);
  EXPECT_EQ(std::get<double>(setting_of(c, "airfoil.cd_polar_cl0")), 0.3);
  expect_same_sections(*c.airfoil, *c.airfoil_unscaled);
  const Case zero = read_edited([](nlohmann::json& j) {
    j["airfoil"]["cd_scale"] = 2.71;
    j["airfoil"]["cd_polar_k"] = 0.0;
    j["airfoil"]["cd_polar_cl0"] = 0.5;
  });
  const bem::DragScaledSection scaled(zero.airfoil_unscaled, 2.71);
  expect_same_sections(*zero.airfoil, scaled);
}

// A known lift of the table: cd = cd_scale cd(table) + k (cl - cl0)^2, the scale on the table only.
TEST(SectionDragShape, DragAtAKnownLiftIsTheScaledTablePlusTheParabola) {
  const Case c = read_edited([](nlohmann::json& j) {
    j["airfoil"]["cd_scale"] = 2.0;
    j["airfoil"]["cd_polar_k"] = 0.03;
  });
  for (double alpha : {-4.0, 0.0, 3.0, 8.0}) {
    const auto table = c.airfoil_unscaled->evaluate(alpha * kDeg, 0.12, 1e6);
    const auto got = c.airfoil->evaluate(alpha * kDeg, 0.12, 1e6);
    EXPECT_EQ(got.cl, table.cl) << alpha;
    EXPECT_DOUBLE_EQ(got.cd, 2.0 * table.cd + 0.03 * (table.cl - 0.3) * (table.cl - 0.3)) << alpha;
  }
  // At the table's 3 deg, cl is well above 0.3: the term is not negligible (a test that can fail).
  const auto at3 = c.airfoil_unscaled->evaluate(3.0 * kDeg, 0.12, 1e6);
  EXPECT_GT(0.03 * (at3.cl - 0.3) * (at3.cl - 0.3), 0.1 * at3.cd);
}

TEST(SectionDragShape, EditingByKeyGivesTheCaseFilesSection) {
  const Case read = read_edited([](nlohmann::json& j) {
    j["airfoil"]["cd_polar_k"] = 0.06;
    j["airfoil"]["cd_polar_cl0"] = 0.4;
  });
  Case edited = read_edited([](nlohmann::json&) {});
  apply_setting(edited, {"airfoil.cd_polar_cl0", 0.4});
  apply_setting(edited, {"airfoil.cd_polar_k", 0.06});
  apply_setting(edited, {"airfoil.cd_scale", 1.5});  // a later drag scale keeps the polar
  apply_setting(edited, {"airfoil.cd_scale", 1.0});
  EXPECT_EQ(std::get<double>(setting_of(edited, "airfoil.cd_polar_k")), 0.06);
  EXPECT_EQ(std::get<double>(setting_of(edited, "airfoil.cd_polar_cl0")), 0.4);
  const Case read_scaled = read_edited([](nlohmann::json& j) {
    j["airfoil"]["cd_scale"] = 1.0;
    j["airfoil"]["cd_polar_k"] = 0.06;
    j["airfoil"]["cd_polar_cl0"] = 0.4;
  });
  expect_same_sections(*edited.airfoil, *read_scaled.airfoil);
  // Without the scale of 1 the same numbers (x 1 is exact).
  expect_same_sections(*edited.airfoil, *read.airfoil);
}

TEST(SectionDragShape, OutOfRangeValuesNameTheKeyAndTheRange) {
  EXPECT_EQ(message_of([] { (void)read_edited([](nlohmann::json& j) { j["airfoil"]["cd_polar_k"] = 1.5; }); }),
            "airfoil.cd_polar_k must be in " + ranges::cd_polar_k.text() + " (got 1.5)");
  EXPECT_EQ(message_of([] { (void)read_edited([](nlohmann::json& j) { j["airfoil"]["cd_polar_cl0"] = -3; }); }),
            "airfoil.cd_polar_cl0 must be in " + ranges::cd_polar_cl0.text() + " (got -3)");
  EXPECT_EQ(ranges::cd_polar_k.text(), "[0, 1]");
  EXPECT_EQ(ranges::cd_polar_cl0.text(), "[-1, 2]");
  Case c = read_edited([](nlohmann::json&) {});
  EXPECT_EQ(message_of([&] { apply_setting(c, {"airfoil.cd_polar_k", -0.01}); }),
            "airfoil.cd_polar_k must be in [0, 1] (got -0.01)");
  EXPECT_EQ(message_of([&] { apply_setting(c, {"airfoil.cd_polar_cl0", 2.5}); }),
            "airfoil.cd_polar_cl0 must be in [-1, 2] (got 2.5)");
  EXPECT_EQ(message_of([&] { apply_setting(c, {"airfoil.cd_polar_k", std::string("big")}); }),
            "airfoil.cd_polar_k must be a number");
  EXPECT_EQ(std::get<double>(setting_of(c, "airfoil.cd_polar_k")), 0.0);  // a refused edit changes nothing
  expect_same_sections(*c.airfoil, *c.airfoil_unscaled);
}

// `propopt bem` reads the same airfoil block: its section carries the polar too.
TEST(SectionDragShape, TheBemCaseReadsThePolar) {
  const nlohmann::json plain = {{"model", "linear"}, {"cl_alpha_per_rad", 5.654867}, {"alpha0_deg", -5.0},
                                {"cl_max", 1.2}, {"cl_min", -1.2}, {"cd0", 0.008}, {"cl_at_cd0", 0.3}, {"cd2", 0.01}};
  nlohmann::json with_polar = plain;
  with_polar["cd_polar_k"] = 0.03;
  with_polar["cd_polar_cl0"] = 0.3;
  const auto a = read_airfoil(plain, "."), b = read_airfoil(with_polar, ".");
  const auto ca = a->evaluate(5.0 * kDeg, 0.12, 1e6), cb = b->evaluate(5.0 * kDeg, 0.12, 1e6);
  EXPECT_EQ(cb.cl, ca.cl);
  EXPECT_DOUBLE_EQ(cb.cd, ca.cd + 0.03 * (ca.cl - 0.3) * (ca.cl - 0.3));
  with_polar["cd_polar_k"] = 2;
  EXPECT_EQ(message_of([&] { (void)read_airfoil(with_polar, "."); }), "airfoil.cd_polar_k must be in [0, 1] (got 2)");
}

}  // namespace
}  // namespace propopt
