// The stacking-sequence notation of the paper's Results section: "[0/90/theta]s" is six plies,
// "[0/90/theta1/theta2]s" eight (the paper's 1- and 2-variable laminates).
#include <gtest/gtest.h>

#include "propopt/base/errors.hpp"
#include "propopt/coupling/laminate_spec.hpp"

namespace propopt {
namespace {

TEST(LaminateSpec, PaperSixPlyLaminateMirrorsToSixPlies) {
  const auto spec = parse_laminate("[0/90/theta]s");
  ASSERT_EQ(spec.variables, std::vector<std::string>{"theta"});
  const std::vector<double> values{30.0};
  EXPECT_EQ(spec.ply_angles(values), (std::vector<double>{0, 90, 30, 30, 90, 0}));
}

TEST(LaminateSpec, PaperEightPlyLaminateHasTwoVariablesInOrder) {
  const auto spec = parse_laminate(" [0/90/theta1/theta2]S ");
  ASSERT_EQ(spec.variables, (std::vector<std::string>{"theta1", "theta2"}));
  const std::vector<double> values{-31.1, -7.59};  // Table 2, max C_T
  EXPECT_EQ(spec.ply_angles(values), (std::vector<double>{0, 90, -31.1, -7.59, -7.59, -31.1, 90, 0}));
  EXPECT_EQ(spec.ply_count(), 8);
}

TEST(LaminateSpec, FixedUnsymmetricAndNegatedVariable) {
  EXPECT_EQ(parse_laminate("[45/-45/0]").ply_angles(), (std::vector<double>{45, -45, 0}));
  const std::vector<double> values{20.0};
  EXPECT_EQ(parse_laminate("[theta/-theta]s").ply_angles(values), (std::vector<double>{20, -20, -20, 20}));
  EXPECT_EQ(parse_laminate("[0/90/22.5]s").ply_angles(), (std::vector<double>{0, 90, 22.5, 22.5, 90, 0}));
}

TEST(LaminateSpec, BadNotationIsInputErrorNamingTheProblem) {
  for (const char* bad : {"", "0/90", "[0/90", "[]", "[0//90]", "[0/9x0]s", "[0/90]t", "[0/95]s"}) {
    try {
      parse_laminate(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("laminate"), std::string::npos);
    }
  }
  try {
    parse_laminate("[0/95]s");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("[-90, 90]"), std::string::npos) << e.what();
  }
}

TEST(LaminateSpec, ValueCountMismatchIsInputError) {
  const auto spec = parse_laminate("[0/90/theta1/theta2]s");
  const std::vector<double> one{10.0};
  EXPECT_THROW(spec.ply_angles(one), InputError);
}

}  // namespace
}  // namespace propopt
