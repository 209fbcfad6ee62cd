// CONMIN termination [810-940]: unscaling, the final active/violated sets and the final report.
#include <algorithm>
#include <cmath>

#include "state.hpp"

namespace conmin::detail {

void State::compute_final_sets() {
  // [840-920] Active: CT <= G_j <= CTAM (CTL/CTBM when linear); violated: G_j > CTAM (CTBM).
  final_active.clear();
  final_violated.clear();
  final_side.clear();
  for (int j = 0; j < ncon; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    const double tol = isc[uj] > 0 ? ctbm : ctam;
    const double gj = g[uj];
    if (gj > tol) {
      final_violated.push_back(j + 1);
      continue;
    }
    if (gj < eff.ct && isc[uj] == 0) continue;
    if (gj < eff.ctl && isc[uj] > 0) continue;
    final_active.push_back(j + 1);
  }
  if (nside == 0) return;
  for (int i = 0; i < ndv; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const double xi_now = x[ui];
    double x12 = std::abs(vlb[ui]);
    if (x12 < 1.) x12 = 1.;
    if ((vlb[ui] - xi_now) / x12 >= -1.0e-6) final_side.push_back(-(i + 1));
    x12 = std::abs(vub[ui]);
    if (x12 < 1.) x12 = 1.;
    if ((xi_now - vub[ui]) / x12 >= -1.0e-6) final_side.push_back(i + 1);
  }
}

void State::finish(TerminationReason why) {
  // [810]
  if (nac >= n3 && report.always()) {
    report.line();
    report.line("     THE NUMBER OF ACTIVE AND VIOLATED CONSTRAINTS EXCEEDS N3-1.");
    report.line("     DIMENSIONED SIZE OF MATRICES A AND B AND VECTOR IC IS INSUFFICIENT");
    report.line("     OPTIMIZATION TERMINATED AND CONTROL RETURNED TO MAIN PROGRAM.");
  }
  if (eff.nscal != 0) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(ndv); ++i) {
      const double si = scal[i];
      if (nside != 0) {
        vlb[i] = si * vlb[i];
        vub[i] = si * vub[i];
      }
      x[i] = si * x[i];
    }
  }
  compute_final_sets();
  if (report.iprint() != 0 && report.always() && nac < n3) print_final_information();
  // The print reuses NAC for its own counts (conmin/README.md, quirk 12.17); with IPRINT = 0 there
  // is no print and NAC keeps the last iteration's count (what a legacy caller reads in /CNMN1/).
  if (nac < n3 && eff.iprint != 0)
    nac = nside != 0 ? static_cast<int>(final_side.size()) : static_cast<int>(final_active.size());
  std::copy(x.begin(), x.end(), x_out.begin());
  reason = why;
  finished = true;
  igoto = ResumePoint::finished;
  pending = Request::finished;
}

}  // namespace conmin::detail
