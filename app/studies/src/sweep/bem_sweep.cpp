// The J sweep of `propopt bem` and its CSV tables.
#include "propopt/studies/sweep/bem_sweep.hpp"

#include <cmath>
#include <numbers>
#include <ostream>
#include <string>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"

namespace propopt {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

std::string at_J(double J) { return "at J = " + number_text(J) + ": "; }

// A NaN or Inf coefficient is a failed analysis (exit 3), never a number in performance.csv.
void require_finite(const bem::Performance& p, double J) {
  for (const double v : {p.CT, p.CP, p.T, p.Q, p.P, p.V})
    if (!std::isfinite(v))
      throw AnalysisError(at_J(J) + "the blade element analysis gave a non-finite result (C_T = " + number_text(p.CT) +
                          ", C_P = " + number_text(p.CP) + ")");
}

}  // namespace

BemSweep run_bem_sweep(const BemCase& c) {
  BemSweep sweep;
  const auto elements = bem::blade_elements(c.propeller, c.analysis.elements);
  for (double J : c.operating.J) {
    try {
      sweep.points.push_back(bem::analyze(c.propeller, elements, *c.airfoil, c.operating.at(J), c.analysis));
    } catch (const std::invalid_argument& e) {
      throw InputError(at_J(J) + e.what());
    } catch (const std::runtime_error& e) {
      throw AnalysisError(at_J(J) + e.what());
    }
    require_finite(sweep.points.back(), J);
    sweep.J.push_back(J);
  }
  return sweep;
}

void write_performance_csv(std::ostream& out, const BemSweep& sweep) {
  out.precision(10);
  out << "J,CT,CP,eta,eta_meaningful,T_N,Q_Nm,P_W,V_m_s\n";
  for (std::size_t i = 0; i < sweep.points.size(); ++i) {
    const bem::Performance& p = sweep.points[i];
    out << sweep.J[i] << ',' << p.CT << ',' << p.CP << ',';
    if (p.eta_meaningful) out << p.eta; else out << "NaN";
    out << ',' << (p.eta_meaningful ? 1 : 0) << ',' << p.T << ',' << p.Q << ',' << p.P << ',' << p.V << '\n';
  }
}

void write_stations_csv(std::ostream& out, const BemSweep& sweep, double radius) {
  out.precision(10);
  out << "J,element,r_over_R,r_m,dr_m,chord_m,beta_deg,phi_deg,alpha_deg,cl,cd,cm,reynolds,W_m_s,a,a_prime,F,"
         "dT_dr_N_per_m,dQ_dr_Nm_per_m,normal_force_N_per_m,chordwise_force_N_per_m,x_cp_over_c,moment_c4_Nm_per_m\n";
  for (std::size_t i = 0; i < sweep.points.size(); ++i) {
    const auto& els = sweep.points[i].elements;
    for (std::size_t k = 0; k < els.size(); ++k) {
      const bem::ElementLoads& e = els[k];
      out << sweep.J[i] << ',' << k << ',' << e.r / radius << ',' << e.r << ',' << e.dr << ',' << e.chord << ','
          << e.beta * kRadToDeg << ',' << e.phi * kRadToDeg << ',' << e.alpha * kRadToDeg << ',' << e.cl << ','
          << e.cd << ',' << e.cm << ',' << e.reynolds << ',' << e.W << ',' << e.a << ',' << e.a_prime << ','
          << e.F << ',' << e.dT_dr << ',' << e.dQ_dr << ',' << e.normal_force << ',' << e.chordwise_force << ','
          << e.x_cp_over_c << ',' << e.moment_c4 << '\n';
    }
  }
}

}  // namespace propopt
