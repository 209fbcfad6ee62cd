// The hypotheses as case settings: laminate.order and propeller.datum_offset_deg are typed edits of
// the case (case_settings.hpp), applied and validated (errors name the key and the allowed values).
#include <gtest/gtest.h>

#include "propopt/base/errors.hpp"
#include "propopt/coupling/case.hpp"
#include "propopt/studies/optimize/optimize_case.hpp"
#include "propopt/studies/paper/hypotheses.hpp"

namespace propopt {
namespace {

OptimizationCase default_optimization_case() { return load_optimization_case(std::nullopt); }

std::string error_of(const OptimizationCase& oc, const CaseSetting& setting) {
  try {
    (void)with_setting(oc, setting);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CaseHypotheses, MidplaneFirstReadsEveryStackOfTheCaseFromTheMidplaneOut) {
  const OptimizationCase oc = default_optimization_case();
  const Case c = with_setting(with_setting(oc, {"laminate.order", std::string("midplane_first")}),
                              {"laminate.values.theta", 30.0}).analysis_case;
  EXPECT_EQ(c.ply_order, PlyOrder::midplane_first);
  EXPECT_EQ(c.ply_angles(), (std::vector<double>{30, 90, 0, 0, 90, 30}));
  const double values[] = {-31.1, -7.59};
  EXPECT_EQ(c.stack("[0/90/theta1/theta2]s").ply_angles(values),
            (std::vector<double>{-7.59, -31.1, 90, 0, 0, 90, -31.1, -7.59}));
  const CaseSetting inside_out{"laminate.order", std::string("inside_out")};
  EXPECT_NE(error_of(oc, inside_out).find("laminate.order must be one of outer_first, midplane_first"), std::string::npos)
      << error_of(oc, inside_out);
}

TEST(CaseHypotheses, DatumOffsetTurnsEverySectionAndIsBounded) {
  const OptimizationCase oc = default_optimization_case();
  const double beta75 = oc.analysis_case.propeller.beta_deg(0.75);
  const Case c = with_setting(oc, {"propeller.datum_offset_deg", -2.0}).analysis_case;
  EXPECT_DOUBLE_EQ(c.propeller.beta_deg(0.75), beta75 - 2.0);
  EXPECT_DOUBLE_EQ(c.propeller.beta_deg(0.4) - oc.analysis_case.propeller.beta_deg(0.4), -2.0);
  const CaseSetting too_far{"propeller.datum_offset_deg", 20.0};
  EXPECT_NE(error_of(oc, too_far).find("propeller.datum_offset_deg must be in [-15, 15]"), std::string::npos)
      << error_of(oc, too_far);
}

}  // namespace
}  // namespace propopt
