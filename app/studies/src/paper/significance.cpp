#include "propopt/studies/paper/significance.hpp"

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

namespace {

// The landscape's points within the threshold of the best value (the grid's or the optimum's).
void count_within_threshold(const SignificanceInput& in, const GridSample& grid, Significance& s) {
  s.grid_points = grid.values.size();
  s.grid_failed = grid.failed;
  if (grid.values.empty()) return;
  double best = in.maximize ? -INFINITY : INFINITY;
  for (const double q : grid.values) best = in.maximize ? std::max(best, q) : std::min(best, q);
  if (std::isfinite(in.optimum)) best = in.maximize ? std::max(best, in.optimum) : std::min(best, in.optimum);
  for (const double q : grid.values) s.within_threshold += std::abs(best - q) <= s.threshold ? 1 : 0;
}

std::string flat_reason(const Significance& s) {
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "flat: %zu of %zu grid points (%.0f %%) are within CONMIN's stopping threshold %.3g of the best "
                "(max(DABFUN, DELFUN |F|))",
                s.within_threshold, s.grid_points, 100.0 * s.fraction_within(), s.threshold);
  return buf;
}

}  // namespace

std::string Significance::label() const {
  if (flat && no_better_than_metal) return "flat; no better than the metal blade";
  if (flat) return "flat";
  if (no_better_than_metal) return "no better than the metal blade";
  return significant ? "significant" : "not a number";
}

Significance assess_significance(const SignificanceInput& in, const GridSample& grid) {
  Significance s;
  s.threshold = conmin_stopping_threshold(in.delfun, in.dabfun, in.F_start, in.initial);
  s.variation = in.space_max - in.space_min;
  s.improvement = in.maximize ? in.optimum - in.initial : in.initial - in.optimum;
  count_within_threshold(in, grid, s);
  if (std::isnan(s.variation) || !std::isfinite(s.improvement)) {
    s.significant = false;
    s.reason = "the optimum or the objective over the design space is not a number";
    return s;
  }
  s.flat = s.variation < s.threshold || (s.grid_points > 0 && s.fraction_within() >= grid.flat_fraction);
  s.no_better_than_metal = s.improvement < s.threshold;
  s.significant = !s.flat && !s.no_better_than_metal;
  std::vector<std::string> why;
  if (s.flat)
    why.push_back(s.grid_points > 0 ? flat_reason(s)
                                    : describe("flat: the objective's variation over the design space", s.variation,
                                               s.threshold));
  if (s.no_better_than_metal)
    why.push_back(describe("no better than the metal blade: the optimum's improvement over the initial (metal) design",
                           s.improvement, s.threshold));
  for (const auto& w : why) s.reason += (s.reason.empty() ? "" : "; ") + w;
  return s;
}

nlohmann::json significance_json(const Significance& s, bool significant) {
  nlohmann::json j = {{"verdict", significant ? "significant" : "no significant optimum"},
                      {"label", significant ? std::string("significant") : s.significant ? "analysis failed" : s.label()},
                      {"threshold", s.threshold},
                      {"improvement_over_initial", s.improvement},
                      {"reason", s.reason}};
  if (s.grid_points > 0)
    j["grid"] = {{"points", s.grid_points}, {"within_threshold_of_best", s.within_threshold},
                 {"fraction_within_threshold", s.fraction_within()}, {"failed_points", s.grid_failed}};
  return j;
}

}  // namespace propopt
