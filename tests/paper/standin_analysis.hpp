// A cheap analytic stand-in for the coupled analysis, shaped like the paper's landscapes: C_T has
// one smooth maximum, C_P one smooth minimum, eta = J C_T / C_P (Eq. 8). Its optima are known in
// closed form for C_T and C_P, so the optimization machinery can be tested without the FE/BEM.
#pragma once

#include <cmath>
#include <span>

#include "propopt/studies/optimize/optimize_objective.hpp"

namespace propopt::test {

struct StandIn {
  double J = 0.5;
  double ct_peak1 = -31.1, ct_peak2 = -7.59;  // the optimum of C_T (Table 2's published angles)
  double cp_dip1 = 30.0, cp_dip2 = 22.96;     // the optimum of C_P (Table 2's published angles)

  PropellerCoefficients operator()(std::span<const double> deg) const {
    const double t1 = deg[0];
    const double t2 = deg.size() > 1 ? deg[1] : 0.0;
    const double d_ct = ((t1 - ct_peak1) * (t1 - ct_peak1) + (t2 - ct_peak2) * (t2 - ct_peak2)) / (2.0 * 35.0 * 35.0);
    const double d_cp = ((t1 - cp_dip1) * (t1 - cp_dip1) + (t2 - cp_dip2) * (t2 - cp_dip2)) / (2.0 * 30.0 * 30.0);
    PropellerCoefficients c;
    c.CT = 0.035 + 0.016 * std::exp(-d_ct);
    c.CP = 0.023 - 0.003 * std::exp(-d_cp);
    c.eta = J * c.CT / c.CP;
    return c;
  }
};

}  // namespace propopt::test
