// Relaxed / Aitken-accelerated fixed-point iteration with divergence detection (aeroelastic_loop.hpp).
#include "propopt/coupling/aeroelastic_loop.hpp"

#include <algorithm>
#include <sstream>

#include "propopt/base/input_ranges.hpp"
#include "propopt/common/output_text.hpp"

namespace propopt {
namespace {

template <class Error>
[[noreturn]] void fail(int passes, const std::string& what) {
  Error e(what);
  e.passes = passes;
  throw e;
}

std::string describe(const char* head, int pass, double value) {
  propopt_common::OutputText s;
  s << head << " at pass " << pass << " (" << value << ")";
  return s.str();
}

// Upper bound of the Aitken factor: 1/(1 - a) for a loop gain a, so 5 allows a = 0.8 in one step
// and still converges (more slowly) for gains closer to 1.
constexpr double kMaxAitkenFactor = 5.0;

}  // namespace

void FixedPointSettings::validate() const {
  if (!(tolerance > 0.0)) throw std::invalid_argument("tolerance must be > 0");
  if (!ranges::loop_passes.contains(max_passes))
    throw std::invalid_argument("max_passes must be in " + ranges::loop_passes.text());
  if (!(relaxation > 0.0 && relaxation <= 1.5)) throw std::invalid_argument("relaxation must be in (0, 1.5]");
  if (!(divergence_limit > 0.0)) throw std::invalid_argument("divergence_limit must be > 0");
  if (growth_passes < 2) throw std::invalid_argument("growth_passes must be >= 2");
}

FixedPointResult solve_fixed_point(const FixedPointMap& G, Eigen::VectorXd x0, const FixedPointSettings& s) {
  s.validate();
  FixedPointResult out;
  Eigen::VectorXd x = std::move(x0);
  Eigen::VectorXd r_prev;
  double omega = s.relaxation;
  int growing = 0;
  for (int pass = 1; pass <= s.max_passes; ++pass) {
    const Eigen::VectorXd gx = G(x);
    if (gx.size() != x.size()) throw std::invalid_argument("fixed-point map changed the vector size");
    if (!gx.allFinite()) fail<FixedPointNotFinite>(pass, describe("the map returned NaN or inf", pass, 0.0));
    const Eigen::VectorXd r = gx - x;
    out.passes = pass;
    out.last_change = r.lpNorm<Eigen::Infinity>();
    if (gx.lpNorm<Eigen::Infinity>() > s.divergence_limit)
      fail<FixedPointDivergence>(pass, "divergence: the value reached " + std::to_string(gx.lpNorm<Eigen::Infinity>()) +
                                           " at pass " + std::to_string(pass) + ", above the limit " +
                                           std::to_string(s.divergence_limit));
    if (out.last_change < s.tolerance) {
      out.x = gx;  // G(x) is the better estimate of the fixed point
      return out;
    }
    if (r_prev.size() == r.size()) {
      const double norm_prev = r_prev.norm();
      out.gain = norm_prev > 0.0 ? r.norm() / norm_prev : 0.0;
      // A plain-map residual that keeps its direction and grows is the signature of a real loop
      // gain above 1 (static divergence); an oscillating one (gain < -1) is cured by relaxation.
      const bool same_direction = r.dot(r_prev) > 0.0;
      growing = (same_direction && r.norm() > norm_prev) ? growing + 1 : 0;
      if (growing >= s.growth_passes)
        fail<FixedPointDivergence>(pass, describe("divergence: the change grew in the same direction for several passes", pass, r.norm()));
      if (s.aitken) {
        // A negative factor means the local loop gain exceeds 1 (or the residual turned sharply,
        // far from linear); fall back to the plain relaxed step and let the growth test decide.
        const Eigen::VectorXd dr = r - r_prev;
        const double dr2 = dr.squaredNorm();
        if (dr2 > 0.0) omega = -omega * r_prev.dot(dr) / dr2;
        if (!(omega > 0.0)) omega = s.relaxation;
        omega = std::min(omega, kMaxAitkenFactor);
      }
    }
    x += omega * r;
    r_prev = r;
  }
  fail<FixedPointNonConvergence>(s.max_passes, describe("no convergence: iteration limit reached, last change", s.max_passes, out.last_change));
}

}  // namespace propopt
