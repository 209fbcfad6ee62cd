// The blade element momentum residual of one element (Ning 2014, written for a propeller) and its
// bracketed solution. Private to the module; analysis.cpp turns the solution into loads.
#pragma once

#include <optional>

#include "bem/section.hpp"

namespace bem::detail {

// Everything the residual needs about one element at one operating point.
struct ElementFlow {
  double r, chord, beta, t_over_c;  // m, m, rad (twist included)
  double V, omega_r;                // axial and rotational speed, m/s
  double sigma_p;                   // local solidity B c / (2 pi r)
  double blades, R, r_hub;          // for the loss factors
  bool tip_loss, hub_loss;
  double reynolds;                  // W0 c / nu with W0 = hypot(V, omega r) (induction ignored, as CCBlade)
};

// State of the element at an inflow angle phi.
struct InflowState {
  double residual;
  double alpha, F, k, kp, a, a_prime;
  SectionCoefficients coefficients;
};

InflowState inflow_state(const ElementFlow& flow, const SectionModel& section, double phi);

// The inflow angle solving the residual: the first sign change found scanning (0, pi/2) upward,
// then the other quadrants, refined by Brent's method. Empty if no bracket exists.
std::optional<double> solve_inflow_angle(const ElementFlow& flow, const SectionModel& section);

}  // namespace bem::detail
