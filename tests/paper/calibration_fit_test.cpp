// The calibration's least-squares fit: a known two-parameter model is recovered exactly, and a
// bound is respected.
#include <gtest/gtest.h>

#include <cmath>

#include "propopt/studies/paper/calibration_fit.hpp"

namespace propopt {
namespace {

// C_T-like model a * (b - J)^2 at three J: the fit recovers a = 0.6, b = 1.1 from exact data.
TEST(CalibrationFit, RecoversAKnownTwoParameterModel) {
  const double Js[] = {0.45, 0.5, 0.8};
  auto model = [](double a, double b, double J) { return a * (b - J) * (b - J); };
  const ResidualFunction r = [&](std::span<const double> p) {
    std::vector<double> out;
    for (double J : Js) out.push_back(model(p[0], p[1], J) / model(0.6, 1.1, J) - 1.0);
    return out;
  };
  const auto fit = fit_least_squares(r, {1.0, 1.3}, {0.1, 0.9}, {3.0, 2.0});
  EXPECT_TRUE(fit.converged) << fit.message;
  EXPECT_NEAR(fit.parameters[0], 0.6, 1e-5);
  EXPECT_NEAR(fit.parameters[1], 1.1, 1e-5);
  EXPECT_LT(fit.sum_of_squares, 1e-10);
}

// With the upper bound of a at 0.5 the fit stops on the bound.
TEST(CalibrationFit, StaysInsideTheBounds) {
  const ResidualFunction r = [](std::span<const double> p) { return std::vector<double>{p[0] - 0.6}; };
  const auto fit = fit_least_squares(r, {0.2}, {0.1}, {0.5});
  EXPECT_NEAR(fit.parameters[0], 0.5, 1e-12);
}

}  // namespace
}  // namespace propopt
