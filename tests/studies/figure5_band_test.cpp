// Fig. 5's band from a sweep: the composite C_T range at each J over the converged points, with the
// points that diverged counted and carried to comparison.csv's failed_analyses (the
// midplane_first variant's J = 0.45 band maximum came from 20 of 25 points, which it did not say).
#include <gtest/gtest.h>

#include <string>

#include "propopt/studies/paper/comparison.hpp"
#include "propopt/studies/paper/figure5_band.hpp"

namespace propopt {
namespace {

SweepRow row(double theta, double J, bool converged, double CT) {
  SweepRow r;
  r.theta_deg = theta;
  r.J = J;
  r.beta75_deg = kFigure5Beta75Deg;
  r.converged = converged;
  r.composite.CT = converged ? CT : std::nan("");
  r.metal.CT = 0.05;
  return r;
}

TEST(Figure5Band, ABandWithADivergedPointReportsIt) {
  SweepResult sweep;
  sweep.spec.J = {0.45};
  sweep.rows = {row(-45, 0.45, false, 0), row(-30, 0.45, true, 0.067), row(0, 0.45, true, 0.052),
                row(30, 0.45, true, 0.049)};
  const auto band = figure5_from_sweep(sweep, kFigure5Beta75Deg);
  ASSERT_EQ(band.size(), 1u);
  EXPECT_EQ(band[0].points, 4);
  EXPECT_EQ(band[0].failed, 1);
  EXPECT_DOUBLE_EQ(band[0].composite_CT_max, 0.067);
  EXPECT_DOUBLE_EQ(band[0].composite_CT_min, 0.049);
  // The row of comparison.csv carries the count in its last column.
  const ComparisonRow r{"midplane_first", "fig5", "composite C_T range max", "CT_J0.45", 0.07, 0.067, "", "", band[0].failed};
  const std::string csv = comparison_csv({r});
  EXPECT_NE(csv.find("significant,label,failed_analyses\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",,,1\n"), std::string::npos) << csv;
}

}  // namespace
}  // namespace propopt
