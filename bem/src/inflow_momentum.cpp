// Blade element momentum theory for a propeller, in the one-unknown form of Ning (2014, "A simple
// solution method for the blade element momentum equations with guaranteed convergence", Wind
// Energy 17) as used by CCBlade, with the propeller sign convention:
//   axial velocity at the disk V (1 + a), tangential omega r (1 - a'),
//   cn = cl cos(phi) - cd sin(phi)  (thrust direction),  ct = cl sin(phi) + cd cos(phi)  (torque),
//   k = sigma' cn / (4 F sin^2 phi),  k' = sigma' ct / (4 F sin phi cos phi),
//   momentum: a = k / (1 - k), a' = k' / (1 + k'),
//   residual  R(phi) = sin(phi) / (1 + a) - (V / omega r) cos(phi) / (1 - a')
//                    = sin(phi) (1 - k) - (V / omega r) cos(phi) (1 + k')     (no division by 1 - k).
// Windmill state with a < -0.4 (k < -2/3) uses Buhl's (2005) empirical relation in place of
// momentum theory, as CCBlade does in its turbine frame (a_turbine = -a).
#include "inflow_momentum.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include "brent.hpp"

namespace bem::detail {
namespace {

constexpr double kPi = std::numbers::pi;

// Prandtl's loss factor F = 2/pi acos(exp(-f)); tiny floor so that k stays finite at the tip.
double prandtl(double f) { return std::max(2.0 / kPi * std::acos(std::exp(-f)), 1e-12); }

// Buhl's high-induction relation for a turbine-frame k_t > 2/3 (0.4 < a_t <= 1), Ning (2014) Eq. (18).
double buhl_axial_induction(double k_t, double F) {
  const double g1 = 2.0 * F * k_t - (10.0 / 9.0 - F);
  const double g2 = std::max(2.0 * F * k_t - F * (4.0 / 3.0 - F), 0.0);
  const double g3 = 2.0 * F * k_t - (25.0 / 9.0 - 2.0 * F);
  if (std::abs(g3) < 1e-6) return 1.0 - 1.0 / (2.0 * std::sqrt(g2));
  return (g1 - std::sqrt(g2)) / g3;
}

}  // namespace

InflowState inflow_state(const ElementFlow& flow, const SectionModel& section, double phi) {
  InflowState s{};
  const double sphi = std::sin(phi), cphi = std::cos(phi);
  s.alpha = flow.beta - phi;
  s.coefficients = section.evaluate(s.alpha, flow.t_over_c, flow.reynolds);
  const double cl = s.coefficients.cl, cd = s.coefficients.cd;
  const double cn = cl * cphi - cd * sphi;
  const double ct = cl * sphi + cd * cphi;

  s.F = 1.0;
  if (flow.tip_loss) s.F *= prandtl(0.5 * flow.blades * (flow.R - flow.r) / (flow.r * std::abs(sphi)));
  if (flow.hub_loss) s.F *= prandtl(0.5 * flow.blades * (flow.r - flow.r_hub) / (flow.r_hub * std::abs(sphi)));

  s.k = flow.sigma_p * cn / (4.0 * s.F * sphi * sphi);
  s.kp = flow.sigma_p * ct / (4.0 * s.F * sphi * cphi);
  s.a_prime = s.kp / (1.0 + s.kp);
  const double lambda_inv = flow.V / flow.omega_r;
  if (s.k >= -2.0 / 3.0) {  // momentum state
    s.a = s.k / (1.0 - s.k);
    s.residual = sphi * (1.0 - s.k) - lambda_inv * cphi * (1.0 + s.kp);
  } else {  // windmill state past a = -0.4: Buhl
    s.a = -buhl_axial_induction(-s.k, s.F);
    s.residual = sphi / (1.0 + s.a) - lambda_inv * cphi * (1.0 + s.kp);
  }
  return s;
}

std::optional<double> solve_inflow_angle(const ElementFlow& flow, const SectionModel& section) {
  constexpr double eps = 1e-6;
  constexpr int scan_points = 10;  // sub-intervals per quadrant in the search for the first bracket (as CCBlade)
  // Quadrants in the order CCBlade searches them for V > 0, omega r > 0; propeller operation is the
  // first, the rest are the windmill / reversed-flow states.
  const std::array<std::pair<double, double>, 4> quadrants{{{eps, kPi / 2},
                                                            {-kPi / 2, -eps},
                                                            {kPi / 2, kPi - eps},
                                                            {-kPi + eps, -kPi / 2}}};
  auto residual = [&](double phi) { return inflow_state(flow, section, phi).residual; };
  for (std::size_t q = 0; q < quadrants.size(); ++q) {
    auto [lo, hi] = quadrants[q];
    const bool backward = (q == 1 || q == 3);  // search from the end nearest phi = 0 or 180 deg
    if (backward) std::swap(lo, hi);
    double x0 = lo, f0 = residual(x0);
    for (int i = 1; i <= scan_points; ++i) {
      const double x1 = lo + (hi - lo) * i / scan_points;
      const double f1 = residual(x1);
      if (std::isfinite(f0) && std::isfinite(f1) && (f0 == 0.0 || f0 * f1 < 0.0 || f1 == 0.0)) {
        return brent_root(residual, x0, x1, f0, f1, 1e-13);
      }
      x0 = x1;
      f0 = f1;
    }
  }
  return std::nullopt;
}

}  // namespace bem::detail
