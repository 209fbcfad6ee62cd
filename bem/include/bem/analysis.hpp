// Blade element analysis of a propeller at one operating point.
//   kinematic: the paper's Eqs. (2)-(3): tan(phi) = V / (2 pi r n), alpha = beta - phi, no induced
//              velocity (and so no tip loss).
//   momentum:  blade element momentum theory with Prandtl's tip loss (hub loss optional), solved per
//              element as Ning's (2014) one-unknown residual in the inflow angle phi, bracketed and
//              refined by Brent's method, so it converges wherever a root exists; a Buhl correction
//              covers the high-induction (windmill brake) state as in CCBlade.
// Integration: midpoint rule over equal-width blade elements (hub to tip).
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "bem/propeller.hpp"
#include "bem/section.hpp"

namespace bem {

enum class Inflow { kinematic, momentum };
const char* to_string(Inflow inflow);
Inflow inflow_from_string(const std::string& name);  // "kinematic" | "momentum"; else std::invalid_argument

struct AnalysisSettings {
  Inflow inflow = Inflow::momentum;
  bool tip_loss = true;   // Prandtl F = 2/pi acos(exp(-B/2 (R - r)/(r sin phi))), momentum only
  bool hub_loss = false;  // the same with (r - R_hub)/(R_hub sin phi)
  int elements = 19;      // number of blade elements (midpoint-rule integration points), the paper's 19
};

struct OperatingPoint {
  double J;                                  // advance ratio V / (n D)
  double rpm;                                // rotational speed
  double rho = 1.225;                        // kg/m^3
  double kinematic_viscosity = 1.46e-5;      // m^2/s, for the Reynolds number
};

struct ElementLoads {
  double r, dr, chord, beta, phi, alpha;  // m, rad (beta includes elastic twist)
  double cl, cd, cm, reynolds, W;         // W = relative speed at the blade, m/s
  double dT_dr, dQ_dr;                    // per blade, N/m and N m/m
  double normal_force;     // per unit span, N/m, normal to the chord, positive toward the suction (thrust) side
  double chordwise_force;  // per unit span, N/m, along the chord, positive toward the trailing edge
  double x_cp_over_c;      // centre of pressure of normal_force from the leading edge (0.25 - cm/cn; 0.25 if cn = 0)
  double moment_c4;        // per unit span, N m/m, section moment about the quarter chord, nose-up positive
  double a, a_prime;       // axial and tangential induction factors (0 for kinematic)
  double F;                // Prandtl loss factor used (1 without loss or for kinematic)
};

struct Performance {
  std::vector<ElementLoads> elements;
  double T, Q, P;          // N, N m, W (all blades)
  double CT, CP, eta;      // CT = T/(rho n^2 D^4), CP = P/(rho n^3 D^5), eta = J CT/CP
  bool eta_meaningful;     // false where T <= 0 or P <= 0 (eta is then set to 0)
  double n, V;             // rev/s, m/s
};

// Numerical trouble in the momentum solution: no inflow angle satisfies the residual at an element.
class NoInflowSolution : public std::runtime_error {
 public:
  NoInflowSolution(int element, double r, const std::string& detail);
  int element() const { return element_; }
  double r() const { return r_; }

 private:
  int element_;
  double r_;
};

// Validates the operating point and settings (std::invalid_argument naming the field).
void validate(const OperatingPoint& op);
void validate(const AnalysisSettings& settings);

// The analysis on settings.elements equal-width elements of `propeller`. elastic_twist_rad is empty
// or has one entry per element, added to beta (nose-up positive increases beta and alpha).
Performance analyze(const Propeller& propeller, const SectionModel& section, const OperatingPoint& op,
                    const AnalysisSettings& settings, std::span<const double> elastic_twist_rad = {});

// The same on elements prepared once (for loops that call the analysis many times);
// settings.elements is ignored, the element count is elements.size().
Performance analyze(const Propeller& propeller, const std::vector<BladeElement>& elements,
                    const SectionModel& section, const OperatingPoint& op, const AnalysisSettings& settings,
                    std::span<const double> elastic_twist_rad = {});

}  // namespace bem
