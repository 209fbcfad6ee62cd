// The blade element analysis: per element inflow (kinematic or momentum), section forces, and the
// midpoint-rule integration of thrust and torque over the blade.
#include "bem/analysis.hpp"
#include "propopt/common/number_text.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "inflow_momentum.hpp"

namespace bem {
namespace {

constexpr double kPi = std::numbers::pi;

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

std::string element_name(std::size_t i, double r) {
  return "element " + std::to_string(i) + " (r = " + std::to_string(r) + " m)";
}

// Inflow angle and induction of one element.
struct InflowSolution {
  double phi, a, a_prime, F, W;
};

// The paper's Eqs. (2)-(3): tan(phi) = V / (2 pi r n), no induced velocity.
InflowSolution kinematic_inflow(const detail::ElementFlow& flow) {
  return {std::atan2(flow.V, flow.omega_r), 0.0, 0.0, 1.0, std::hypot(flow.V, flow.omega_r)};
}

InflowSolution momentum_inflow(const detail::ElementFlow& flow, const SectionModel& section, std::size_t index) {
  const auto phi = detail::solve_inflow_angle(flow, section);
  if (!phi)
    throw NoInflowSolution(static_cast<int>(index), flow.r,
                           "the momentum residual has no root for any inflow angle");
  const detail::InflowState s = detail::inflow_state(flow, section, *phi);
  // Relative speed from the velocity triangle (V (1 + a), omega r (1 - a')), as CCBlade does.
  const double W = std::hypot(flow.V * (1.0 + s.a), flow.omega_r * (1.0 - s.a_prime));
  return {*phi, s.a, s.a_prime, s.F, W};
}

// Section forces of one element at a known inflow, per unit span of one blade.
ElementLoads element_loads(const detail::ElementFlow& flow, const InflowSolution& in, const SectionModel& section,
                           double rho, double dr) {
  ElementLoads e{};
  e.r = flow.r;
  e.dr = dr;
  e.chord = flow.chord;
  e.beta = flow.beta;
  e.phi = in.phi;
  e.alpha = flow.beta - in.phi;
  const SectionCoefficients c = section.evaluate(e.alpha, flow.t_over_c, flow.reynolds);
  e.cl = c.cl;
  e.cd = c.cd;
  e.cm = c.cm;
  e.reynolds = flow.reynolds;
  e.W = in.W;
  e.a = in.a;
  e.a_prime = in.a_prime;
  e.F = in.F;
  const double q_c = 0.5 * rho * in.W * in.W * flow.chord;  // dynamic pressure times chord
  const double sphi = std::sin(in.phi), cphi = std::cos(in.phi);
  e.dT_dr = q_c * (c.cl * cphi - c.cd * sphi);           // lift and drag resolved on the axis
  e.dQ_dr = q_c * (c.cl * sphi + c.cd * cphi) * flow.r;  // and in the plane of rotation, times r
  const double sa = std::sin(e.alpha), ca = std::cos(e.alpha);
  const double cn = c.cl * ca + c.cd * sa;  // normal to the chord, toward the suction side
  e.normal_force = q_c * cn;
  e.chordwise_force = q_c * (c.cd * ca - c.cl * sa);  // toward the trailing edge
  e.moment_c4 = q_c * flow.chord * c.cm;
  // Centre of pressure 0.25 - cm/cn; with no normal force the moment is a pure couple: report c/4.
  e.x_cp_over_c = std::abs(cn) > 1e-9 ? 0.25 - c.cm / cn : 0.25;
  return e;
}

void check_finite(const ElementLoads& e, std::size_t i) {
  const double values[] = {e.phi, e.alpha, e.cl, e.cd, e.cm, e.W, e.dT_dr, e.dQ_dr, e.normal_force,
                           e.chordwise_force, e.x_cp_over_c, e.a, e.a_prime};
  for (double v : values)
    if (!std::isfinite(v))
      throw std::runtime_error("bem: non-finite loads at " + element_name(i, e.r));
}

}  // namespace

const char* to_string(Inflow inflow) { return inflow == Inflow::kinematic ? "kinematic" : "momentum"; }

Inflow inflow_from_string(const std::string& name) {
  if (name == "kinematic") return Inflow::kinematic;
  if (name == "momentum") return Inflow::momentum;
  throw std::invalid_argument("inflow must be \"kinematic\" or \"momentum\" (got \"" + name + "\")");
}

NoInflowSolution::NoInflowSolution(int element, double r, const std::string& detail)
    : std::runtime_error("bem: no inflow solution at element " + std::to_string(element) + " (r = " +
                         std::to_string(r) + " m): " + detail),
      element_(element),
      r_(r) {}

void validate(const OperatingPoint& op) {
  require(std::isfinite(op.J) && op.J > 0.0 && op.J < 10.0, "J must be in (0, 10) (got " + propopt_common::shown_number(op.J) + ")");
  require(std::isfinite(op.rpm) && op.rpm > 0.0 && op.rpm < 1e6, "rpm must be > 0 (got " + propopt_common::shown_number(op.rpm) + ")");
  require(std::isfinite(op.rho) && op.rho > 0.0 && op.rho < 2000.0,
          "rho must be in (0, 2000) kg/m^3 (got " + propopt_common::shown_number(op.rho) + ")");
  require(std::isfinite(op.kinematic_viscosity) && op.kinematic_viscosity > 0.0 && op.kinematic_viscosity < 1.0,
          "kinematic_viscosity must be in (0, 1) m^2/s (got " + propopt_common::shown_number(op.kinematic_viscosity) + ")");
}

void validate(const AnalysisSettings& settings) {
  require(settings.elements >= 1 && settings.elements <= 10000,
          "elements must be in 1..10000 (got " + propopt_common::shown_number(settings.elements) + ")");
}

Performance analyze(const Propeller& propeller, const SectionModel& section, const OperatingPoint& op,
                    const AnalysisSettings& settings, std::span<const double> elastic_twist_rad) {
  validate(settings);
  propeller.validate();
  return analyze(propeller, blade_elements(propeller, settings.elements), section, op, settings,
                 elastic_twist_rad);
}

Performance analyze(const Propeller& propeller, const std::vector<BladeElement>& elements,
                    const SectionModel& section, const OperatingPoint& op, const AnalysisSettings& settings,
                    std::span<const double> elastic_twist_rad) {
  validate(op);
  require(!elements.empty(), "elements must not be empty");
  require(elastic_twist_rad.empty() || elastic_twist_rad.size() == elements.size(),
          "elastic_twist_rad must be empty or have one value per element (" + std::to_string(elements.size()) +
              ", got " + std::to_string(elastic_twist_rad.size()) + ")");
  Performance perf{};
  perf.n = op.rpm / 60.0;
  perf.V = op.J * perf.n * propeller.diameter;
  const double omega = 2.0 * kPi * perf.n;
  const double R = propeller.radius();
  perf.elements.reserve(elements.size());
  double T = 0.0, Q = 0.0;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const BladeElement& be = elements[i];
    const double twist = elastic_twist_rad.empty() ? 0.0 : elastic_twist_rad[i];
    require(std::isfinite(twist), "elastic_twist_rad[" + std::to_string(i) + "] must be finite");
    detail::ElementFlow flow{};
    flow.r = be.r;
    flow.chord = be.chord;
    flow.beta = be.beta_rad + twist;
    flow.t_over_c = be.t_over_c;
    flow.V = perf.V;
    flow.omega_r = omega * be.r;
    flow.sigma_p = propeller.blades * be.chord / (2.0 * kPi * be.r);
    flow.blades = propeller.blades;
    flow.R = R;
    flow.r_hub = propeller.hub_radius_over_R * R;
    flow.tip_loss = settings.tip_loss;
    flow.hub_loss = settings.hub_loss && flow.r_hub > 0.0;
    flow.reynolds = std::hypot(flow.V, flow.omega_r) * be.chord / op.kinematic_viscosity;
    const InflowSolution in = settings.inflow == bem::Inflow::kinematic ? kinematic_inflow(flow)
                                                                : momentum_inflow(flow, section, i);
    ElementLoads e = element_loads(flow, in, section, op.rho, be.dr);
    check_finite(e, i);
    T += e.dT_dr * be.dr;  // midpoint rule, per blade
    Q += e.dQ_dr * be.dr;
    perf.elements.push_back(e);
  }
  perf.T = propeller.blades * T;
  perf.Q = propeller.blades * Q;
  perf.P = omega * perf.Q;
  const double D = propeller.diameter;
  perf.CT = perf.T / (op.rho * perf.n * perf.n * D * D * D * D);
  perf.CP = perf.P / (op.rho * perf.n * perf.n * perf.n * D * D * D * D * D);
  perf.eta_meaningful = perf.T > 0.0 && perf.P > 0.0;
  perf.eta = perf.eta_meaningful ? op.J * perf.CT / perf.CP : 0.0;
  return perf;
}

}  // namespace bem
