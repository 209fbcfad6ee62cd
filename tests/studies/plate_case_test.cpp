// The case file of `propopt plate` read through the checked accessor: a bad value is an InputError
// naming the key and the range of the one range table (input_ranges.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/studies/plate/plate_case.hpp"

namespace propopt {
namespace {

// The isotropic strip of the README's `propopt plate` example (1 m x 0.1 m x 4 mm aluminium).
nlohmann::json strip() {
  return {{"geometry", {{"length", 1.0}, {"width", 0.1}, {"thickness", 0.004}}},
          {"material", {{"E", 71e9}, {"nu", 0.33}}},
          {"boundary", "clamped-root"},
          {"load", {{"tip_line_load", 10.0}}}};
}

std::string error_of(const std::function<void(nlohmann::json&)>& edit) {
  auto j = strip();
  edit(j);
  try {
    (void)parse_plate_case(j);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(PlateCase, TheStripIsReadWithTheDefaultMesh) {
  const auto c = parse_plate_case(strip());
  EXPECT_EQ(c.length, 1.0);
  EXPECT_EQ(c.h_root, 0.004);
  EXPECT_EQ(c.load_kind, PlateLoadKind::tip_line_load);
  EXPECT_EQ(c.span_elements, 40);
  EXPECT_EQ(c.chord_elements, 4);
}

TEST(PlateCase, OutOfRangeValuesNameTheKeyAndTheTablesRange) {
  EXPECT_EQ(error_of([](auto& j) { j["mesh"] = {{"span_elements", 0}}; }),
            "mesh.span_elements must be in " + ranges::plate_mesh_elements.text() + " (got 0)");
  EXPECT_EQ(error_of([](auto& j) { j["material"]["nu"] = 0.5; }),
            "material.nu must be in " + ranges::plate_isotropic_nu.text() + " (got 0.5)");
  EXPECT_EQ(error_of([](auto& j) { j["layup"] = {0.0, 400.0}; }),
            "layup[1] (degrees) must be in " + ranges::plate_ply_angle_deg.text() + " (got 400)");
  EXPECT_EQ(error_of([](auto& j) { j["layup"] = nlohmann::json::array(); }),
            "the number of ply angles in 'layup' must be in " + ranges::plate_plies.text() + " (got 0)");
  EXPECT_EQ(error_of([](auto& j) { j["settings"] = {{"shear_correction", 1.5}}; }),
            "settings.shear_correction must be in " + ranges::plate_shear_correction.text() + " (got 1.5)");
  EXPECT_EQ(error_of([](auto& j) { j["geometry"]["width"] = -0.1; }), "geometry.width must be > 0 (got -0.1)");
  EXPECT_EQ(error_of([](auto& j) { j.erase("boundary"); }), "boundary is missing");
  EXPECT_EQ(error_of([](auto& j) { j["settings"] = {{"solver", "dense"}}; }),
            "settings.solver must be one of banded, sparse, condensed (got \"dense\")");
  EXPECT_EQ(error_of([](auto& j) { j["mesh"] = {{"span_elements", 1000}, {"chord_elements", 41}}; }),
            "mesh: span_elements * chord_elements must be <= 40000");
}

// settings.solver "condensed": the README strip's tip deflection and twist as with the default
// banded solver (to round-off), from 5 fewer equations an element, and result.json names it.
TEST(PlateCase, TheCondensedSolverGivesTheBandedAnswerWithFewerEquations) {
  auto j = strip();
  const auto banded = solve_plate_case(parse_plate_case(j));
  j["settings"] = {{"solver", "condensed"}};
  const auto c = parse_plate_case(j);
  const auto condensed = solve_plate_case(c);
  // Round-off of a thin strip's K (a/h = 250): the banded and sparse solvers differ by 2.9e-9 of
  // w here, the condensed and banded ones by 3.9e-9.
  EXPECT_NEAR(condensed.w_tip_mid, banded.w_tip_mid, 1e-8 * std::abs(banded.w_tip_mid));
  EXPECT_NE(banded.w_tip_mid, 0.0);
  EXPECT_EQ(condensed.equations, banded.equations - 5 * c.span_elements * c.chord_elements);
  EXPECT_EQ(plate_result_json(c, condensed)["element"]["solver"], "banded LAPACK dpbtrf, element centre nodes condensed");
}

}  // namespace
}  // namespace propopt
