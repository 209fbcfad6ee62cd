// The case file: the default case carries the paper's material, unknown keys and values out of
// range are InputErrors naming the key path.
#include <gtest/gtest.h>

#include "coupling_test_case.hpp"
#include "propopt/base/errors.hpp"
#include "propopt/case_formats/bem_case.hpp"  // read_json_file
#include "propopt/case_formats/case_file.hpp"
#include "propopt/coupling/aeroelastic.hpp"

namespace propopt {
namespace {

// The default case file with an edit of its JSON, read (for what the reader checks).
Case read_edited(const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = read_json_file(default_case_path());
  edit(j);
  return case_from_json(j, default_case_path().parent_path());
}

// The message of the InputError reading the edited default case throws; empty if it reads.
std::string error_of(const std::function<void(nlohmann::json&)>& edit) {
  try {
    read_edited(edit);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Case, DefaultCaseHasThePapersCarbonEpoxyAndLaminate) {
  const Case c = default_case();
  EXPECT_DOUBLE_EQ(c.material.E11, 153e9);  // the paper's Procedure section
  EXPECT_DOUBLE_EQ(c.material.E22, 10.9e9);
  EXPECT_DOUBLE_EQ(c.material.G12, 5.9e9);
  EXPECT_DOUBLE_EQ(c.material.G13, 5.9e9);
  EXPECT_DOUBLE_EQ(c.material.nu12, 0.3);
  EXPECT_EQ(c.laminate.text, "[0/90/theta]s");
  EXPECT_EQ(c.analysis.elements, 19);       // 19 blade elements
  EXPECT_EQ(c.structure.chord_elements, 4); // 4 finite elements across the chord
  EXPECT_DOUBLE_EQ(c.propeller.diameter, 3.048);
}

TEST(Case, UnknownKeysAreRejectedWithTheirPath) {
  EXPECT_NE(error_of([](nlohmann::json& j) { j["structure"]["bogus"] = 1; }).find("structure.bogus"), std::string::npos);
  EXPECT_NE(error_of([](nlohmann::json& j) { j["bogus_block"] = 1; }).find("bogus_block"), std::string::npos);
  EXPECT_NE(error_of([](nlohmann::json& j) { j["laminate"]["values"]["phi"] = 1; }).find("laminate.values.phi"),
            std::string::npos);
}

TEST(Case, OutOfRangeValuesNameTheFieldAndTheRange) {
  const auto e = error_of([](nlohmann::json& j) { j["structure"]["pitch_axis_over_c"] = 1.3; });
  EXPECT_NE(e.find("structure.pitch_axis_over_c must be in [0, 1]"), std::string::npos) << e;
  EXPECT_NE(error_of([](nlohmann::json& j) { j["aeroelastic"]["relaxation"] = 0; }).find("aeroelastic.relaxation"),
            std::string::npos);
  EXPECT_NE(error_of([](nlohmann::json& j) { j["laminate"]["stack"] = "[0/90/theta"; }).find("laminate.stack"),
            std::string::npos);
  EXPECT_NE(error_of([](nlohmann::json& j) { j["aeroelastic"]["centrifugal_stiffening"] = 1; })
                .find("aeroelastic.centrifugal_stiffening must be true or false"),
            std::string::npos);
  EXPECT_NE(error_of([](nlohmann::json& j) { j["material"].erase("G23"); }).find("material.G23"), std::string::npos);
}

// The coupling tests build the default case in code (they link only propopt_coupling): reading
// reference/cases/default.json must give that case, the same analysis bit for bit.
TEST(Case, DefaultCaseFileIsTheCaseTheCouplingTestsBuild) {
  const Case read = default_case(), built = coupling_test::default_case();
  EXPECT_EQ(read.operating.J, built.operating.J);
  EXPECT_EQ(read.laminate_values, built.laminate_values);
  EXPECT_EQ(read.metal.name, built.metal.name);
  const std::vector<double> plies{0, 90, -22.5, -22.5, 90, 0};
  const CoupledAnalysis ra(read), ba(built);
  const CoupledResult a = ra.run(plies, {0.5, 15.0}), b = ba.run(plies, {0.5, 15.0});
  EXPECT_EQ(a.CT, b.CT);
  EXPECT_EQ(a.CP, b.CP);
  EXPECT_EQ(a.tip_twist_deg, b.tip_twist_deg);
  const CoupledResult m = ra.run_metal({0.8, 25.0}), n = ba.run_metal({0.8, 25.0});
  EXPECT_EQ(m.CT, n.CT);
  EXPECT_EQ(m.CP, n.CP);
}

TEST(CentrifugalStiffening, DensityIsReadAndCheckedPerMaterialBlock) {
  const Case c = read_edited([](nlohmann::json& j) {
    j["material"]["density"] = 1600.0;
    j["metal"]["density"] = 2800.0;
  });
  EXPECT_EQ(c.material_density, 1600.0);
  EXPECT_EQ(c.metal.density, 2800.0);
  EXPECT_EQ(default_case().metal.density, 2700.0);
  try {
    read_edited([](nlohmann::json& j) { j["material"]["density"] = -1.0; });
    FAIL() << "a negative density was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("material.density must be in (0"), std::string::npos) << e.what();
  }
}

// structure.solver "banded_condensed": the element centre nodes condensed out of the blade plate.
// The coupled C_T of a coupled laminate equals the default solver's to far below the printed
// digits (the same linear system, other round-off), and a misspelt solver names the choices.
TEST(Case, TheCondensedPlateSolverGivesTheDefaultCoupledThrust) {
  const Case condensed = read_edited([](nlohmann::json& j) { j["structure"]["solver"] = "banded_condensed"; });
  EXPECT_EQ(condensed.structure.plate.solver, fem::PlateSettings::Solver::banded_condensed);
  const std::vector<double> plies{0, 90, -30, -30, 90, 0};
  const double ct_default = CoupledAnalysis(default_case()).run(plies, {0.5, 15.0}).CT;
  const double ct_condensed = CoupledAnalysis(condensed).run(plies, {0.5, 15.0}).CT;
  EXPECT_NEAR(ct_condensed, ct_default, 1e-7 * ct_default);
  EXPECT_NE(error_of([](nlohmann::json& j) { j["structure"]["solver"] = "condensed"; }).find("banded_condensed"),
            std::string::npos);
}

}  // namespace
}  // namespace propopt
