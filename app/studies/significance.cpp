#include "significance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace propopt {
namespace {

std::string describe(const char* what, double value, double threshold) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s %.3g is below CONMIN's stopping threshold %.3g (max(DABFUN, DELFUN |F|))",
                what, value, threshold);
  return buf;
}

}  // namespace

double conmin_stopping_threshold(double delfun, double dabfun, double F_start, double F_reference) {
  const double relative = delfun > 0.0 ? delfun : 1e-4;  // CNMN00: DELFUN <= 0 -> 0.0001
  double absolute = dabfun > 0.0 ? dabfun : 0.001 * std::abs(F_start);  // set after the first evaluation
  absolute = std::max(absolute, 1e-10);
  return std::max(absolute, relative * std::abs(F_reference));
}

Significance assess_significance(const SignificanceInput& in) {
  Significance s;
  s.threshold = conmin_stopping_threshold(in.delfun, in.dabfun, in.F_start, in.initial);
  s.variation = in.space_max - in.space_min;
  s.improvement = in.maximize ? in.optimum - in.initial : in.initial - in.optimum;
  if (std::isnan(s.variation) || !std::isfinite(s.improvement)) {
    s.significant = false;
    s.reason = "the optimum or the objective over the design space is not a number";
  } else if (s.variation < s.threshold) {
    s.significant = false;
    s.reason = describe("the objective's variation over the design space", s.variation, s.threshold);
  } else if (s.improvement < s.threshold) {
    s.significant = false;
    s.reason = describe("the optimum's improvement over the initial (metal) design", s.improvement, s.threshold);
  }
  return s;
}

nlohmann::json significance_json(const Significance& s, bool significant) {
  return {{"verdict", significant ? "significant" : "no significant optimum"},
          {"threshold", s.threshold},
          {"improvement_over_initial", s.improvement},
          {"reason", s.reason}};
}

}  // namespace propopt
