// CNMN06: the one-dimensional search with constraints or bounds. Each pass first edits s for the
// side constraints (ALPSID), then tries A2, A3 (two-point interpolation of the constraints and the
// objective) and A4 (three-point interpolation), and keeps the best design. x moves
// incrementally and steps back by subtraction (conmin/README.md, quirk 12.3).
#include <cmath>
#include <span>

#include "state.hpp"

namespace conmin::detail {

Routine State::constrained_search() {
  const auto n = static_cast<std::size_t>(ndv);
  const auto m = static_cast<std::size_t>(ncon);
  auto move = [&](double step) {
    for (std::size_t i = 0; i < n; ++i) x[i] = x[i] + step * s[i];
  };
  // Both prints are also guarded at their calls, so that a run without a report makes no call.
  auto print_design = [&](const char* label, double alpha) {
    if (!report.at(5)) return;
    if (label) {
      report.line();
      report.line(label);
    }
    report.line();
    report.line();
    report.line("     PROPOSED DESIGN");
    report.line("     ALPHA =" + fortran_e(alpha, 12, 5));
    report.line("     X-VECTOR");
    std::vector<double> shown(n);
    for (std::size_t i = 0; i < n; ++i) shown[i] = eff.nscal == 0 ? x[i] : scal[i] * x[i];
    report.values(shown, 1, 8, 12, 4);
  };
  auto print_result = [&](double f) {
    if (!report.at(5)) return;
    report.line();
    report.line("     OBJ =" + fortran_e(f, 13, 5));
    if (ncon == 0) return;
    report.line();
    report.line("     CONSTRAINT VALUES");
    report.values(std::span<const double>(g.data(), m), 1, 8, 12, 4);
  };
  // The largest violation max(0, G_j - tolerance) and the number of violated constraints.
  auto violation = [&](const Array<double>& values, double& cv, int& violated) {
    cv = 0.;
    violated = 0;
    for (std::size_t j = 0; j < m; ++j) {
      const double cc = isc[j] > 0 ? ctbm : ctam;
      const double cj = values[j] - cc;
      if (cj > 0.) ++violated;
      if (cj > cv) cv = cj;
    }
  };

  // [140-160] violation() of G1 (the start) and of G (the trial point) in one pass over the
  // constraints, as CNMN06's loop 160 takes them, with the count at the trial point: one loop
  // instead of two (docs/performance.md, "CONMIN port").
  auto violation_before_and_after = [&](double& cv_before, double& cv_after, int& violated) {
    const double linear_tolerance = ctbm;
    const double tolerance = ctam;
    double largest_before = 0.;
    double largest_after = 0.;
    int count = 0;
    for (std::size_t j = 0; j < m; ++j) {
      const double cc = isc[j] > 0 ? linear_tolerance : tolerance;
      const double before = g1[j] - cc;
      const double after = g[j] - cc;
      if (after > 0.) ++count;
      if (before > largest_before) largest_before = before;
      if (after > largest_after) largest_after = after;
    }
    cv_before = largest_before;
    cv_after = largest_after;
    violated = count;
  };

  if (report.at(5)) {
    report.blank_lines(4);
    report.line();
    report.line("* * * CONSTRAINED ONE-DIMENSIONAL SEARCH INFORMATION * * *");
  }
  alpsav = alp;
  icount = 0;
  alptot = 0.;
  ctam = std::abs(eff.ctmin);
  ctbm = std::abs(eff.ctlmin);
  for (;;) {
    // [20] Begin a pass: impose the side constraints on s.
    a2 = alpsav;
    ++icount;
    alpsid = 1.0e+20;
    alp = 0.;
    f1 = obj;
    int ksid = 0;
    if (nside != 0) {
      for (std::size_t i = 0; i < n; ++i) {
        double si = s[i];
        if (!(std::abs(si) > 1.0e-20)) {
          s[i] = 0.;
          slope = slope - si * df[i];
          continue;
        }
        const double xi_now = x[i];
        si = 1. / si;
        const bool toward_upper = si > 0.;
        const double xi2 = toward_upper ? vub[i] : vlb[i];
        double xi1 = std::abs(xi2);
        if (xi1 < 1.) xi1 = 1.;
        const double gi = toward_upper ? (xi_now - xi2) / xi1 : (xi2 - xi_now) / xi1;
        if (gi > -1.0e-6) {
          // The move would violate this bound: freeze the variable.
          slope = slope - s[i] * df[i];
          s[i] = 0.;
          ++ksid;
          continue;
        }
        const double alpa = (xi2 - xi_now) * si;
        if (alpa < alpsid) alpsid = alpa;
      }
      if (a2 > alpsid) a2 = alpsid;
    }
    // [70] Ill-conditioning.
    if (ksid == ndv || icount > 10) break;
    if (nvc == 0 && slope > 0.) break;
    alpfes = -1.;
    alpmin = -1.;
    alpln = lit(1.1f) * alpsid;
    alpnc = alpsid;
    alpca = alpsid;
    for (std::size_t j = 0; j < m; ++j) g1[j] = g[j];
    // [90] Move a distance A2*s.
    alptot = alptot + a2;
    move(a2);
    if (report.at(5)) print_design(nullptr, a2);
    ++ncal[0];
    co_yield Request::evaluate;  // JGOTO = 1
    // [140]
    f2 = obj;
    if (report.at(5)) print_result(f2);
    int nvc1 = 0;
    violation_before_and_after(cv1, cv2, nvc1);
    igood1 = cv1 > 0. ? 1 : 0;
    igood2 = cv2 > 0. ? 1 : 0;
    alp = a2;
    obj = f2;
    // F2 violates fewer constraints than F1 but still violates some: accept it.
    if (nvc1 < nvc && nvc1 > 0) break;
    // IBEST: the minimum violation if any, else the minimum objective.
    if (igood1 == 0 && igood2 == 0) {
      ibest = f2 <= f1 ? 2 : 1;
    } else {
      ibest = cv1 >= cv2 ? 2 : 1;
    }
    int mode = 1;
    if (cv2 > cv1) {
      alpln = a2;
      alpnc = a2;
      alpca = a2;
    }
    // [200-220] Two-point (linear) interpolation of each constraint.
    for (std::size_t j = 0; j < m; ++j) {
      const double c1 = g1[j];
      const double c2 = g[j];
      if (isc[j] != 0) {
        if (c1 >= 1.0e-5 && c1 <= ctbm) continue;
        alp = interpolate_zero(mode, 0., 0., c1, a2, c2, 0., 0.);
        if (alp <= 0.) continue;
        if (c1 > ctbm && alp > alpfes) alpfes = alp;
        if (c1 < eff.ctl && alp < alpln) alpln = alp;
      } else {
        if (c1 >= 1.0e-5 && c1 <= ctam) continue;
        alp = interpolate_zero(mode, 0., 0., c1, a2, c2, 0., 0.);
        if (alp <= 0.) continue;
        if (c1 > ctam && alp > alpfes) alpfes = alp;
        if (c1 < eff.ct && alp < alpnc) alpnc = alp;
      }
    }
    // [230] Alpha that minimises the objective.
    if (!(eff.linobj > 0 || slope >= 0.))
      alpmin = interpolate_minimum(mode, 0., 0., f1, slope, a2, f2, 0., 0., 0., 0.);
    // [240] Proposed A3.
    a3 = alpfes;
    if (alpmin > a3) a3 = alpmin;
    if (a3 <= 0.) a3 = alpsid;
    if (a3 > alpnc) a3 = alpnc;
    if (a3 > alpln) a3 = alpln;
    if (a3 <= 1.0e-20) a3 = 1.0e-20;
    const double alpb = 1. - a2 / a3;
    const double alpa = 1. - alpsid / a3;
    const bool at_side = std::abs(alpb) < 1.0e-10 && std::abs(alpa) < 1.0e-10;
    if (at_side && ibest == 2) continue;  // A3 = A2 = ALPSID and F2 best: new side pass
    for (std::size_t j = 0; j < m; ++j) g2[j] = g[j];
    if (std::abs(alpb) < 1.0e-10) a3 = lit(.9f) * a2;
    if (a3 < (lit(.01f) * a2)) a3 = lit(.01f) * a2;
    if (a3 > (5. * a2)) a3 = 5. * a2;
    if (a3 > alpsid) a3 = alpsid;
    alp = a3 - a2;
    alptot = alptot + alp;
    move(alp);
    if (report.at(5)) print_design("     TWO-POINT INTERPOLATION", a3);
    ++ncal[0];
    co_yield Request::evaluate;  // JGOTO = 2
    // [310]
    f3 = obj;
    if (report.at(5)) print_result(f3);
    violation(g, cv3, nvc1);
    igood3 = cv3 > 0. ? 1 : 0;
    // The best of F1/F2 against F3.
    if (ibest == 2) {
      if (igood2 == 0 && igood3 == 0) {
        if (f3 <= f2) ibest = 3;
      } else if (cv2 >= cv3) {
        ibest = 3;
      }
    } else {
      if (igood1 == 0 && igood3 == 0) {
        if (f3 <= f1) ibest = 3;
      } else if (cv1 >= cv3) {
        ibest = 3;
      }
    }
    alp = a3;
    obj = f3;
    if (nvc1 < nvc) break;
    if (eff.linobj != 0 && nlnc == ncon) break;
    const double alpb3 = 1. - alpln / a3;
    if ((std::abs(alpb3) < 1.0e-20 && ibest == 3) && (igood3 == 0)) break;
    const double alpa3 = 1. - alpsid / a3;
    if (std::abs(alpa3) < 1.0e-20 && ibest == 3) continue;  // new side pass
    // [285] Three-point interpolation.
    alpnc = alpsid;
    alpca = alpsid;
    alpfes = -1.;
    alpmin = -1.;
    if (!(a3 <= a2 || cv3 <= cv2)) {
      alpln = a3;
      alpnc = a3;
      alpca = a3;
    }
    for (std::size_t j = 0; j < m; ++j) {
      const double c1 = g1[j];
      const double c2 = g2[j];
      const double c3 = g[j];
      if (isc[j] != 0) {
        // Linear: only ALPFES; ALPLN stays as before.
        if (c1 <= ctbm) continue;
        mode = 1;
        alp = interpolate_zero(mode, 0., 0., c1, a3, c3, 0., 0.);
        if (alp > alpfes) alpfes = alp;
        continue;
      }
      mode = 2;
      alp = interpolate_zero(mode, 0., 0., c1, a2, c2, a3, c3);
      if (alp <= 0.) continue;
      const bool currently_active = (c1 >= eff.ct && c1 <= 0.) || !(c1 > ctam || c1 < 0.);
      if (currently_active) {
        // The next zero after the first: when the active constraint is met again.
        const double first = alp;
        alp = interpolate_zero(mode, first, 0., c1, a2, c2, a3, c3);
        if (alp < alpca && alp >= first) alpca = alp;
        continue;
      }
      if (alp > alpfes && c1 > ctam) alpfes = alp;
      if (alp < alpnc && c1 < 0.) alpnc = alp;
    }
    // [440]
    if (!(eff.linobj > 0 || slope > 0.)) {
      mode = 3;
      if (a2 > a3 && (igood2 == 0 && ibest == 2)) mode = 2;
      alpmin = interpolate_minimum(mode, 0., 0., f1, slope, a2, f2, a3, f3, 0., 0.);
    }
    // [450] Proposed A4.
    a4 = alpfes;
    if (alpmin > a4) a4 = alpmin;
    if (a4 <= 0.) a4 = alpsid;
    if (a4 > alpln) a4 = alpln;
    if (a4 > alpnc) a4 = alpnc;
    if (a4 > alpca) a4 = alpca;
    if (a4 > (5. * a3)) a4 = 5. * a3;
    if (ibest == 3)
      for (std::size_t j = 0; j < m; ++j) g2[j] = g[j];
    alp = a4 - a3;
    if ((igood1 == 0 && igood3 == 1) && std::abs(alp) < 1.0e-20) a4 = lit(.9f) * a3;
    alp = a4 - a3;
    alptot = alptot + alp;
    move(alp);
    if (report.at(5)) print_design("     THREE-POINT INTERPOLATION", a4);
    ++ncal[0];
    co_yield Request::evaluate;  // JGOTO = 3
    // [520]
    f4 = obj;
    if (report.at(5)) print_result(f4);
    int unused4 = 0;
    violation(g, cv4, unused4);
    igood4 = cv4 > 0. ? 1 : 0;
    alp = a4;
    obj = f4;
    // [560-700] Keep F4 or step back to the best earlier design.
    const double f_best = ibest == 1 ? f1 : ibest == 2 ? f2 : f3;
    const double cv_best = ibest == 1 ? cv1 : ibest == 2 ? cv2 : cv3;
    const int igood_best = ibest == 1 ? igood1 : ibest == 2 ? igood2 : igood3;
    const bool f4_wins = (igood_best == 0 && igood4 == 0) ? f4 <= f_best : cv_best > cv4;
    if (f4_wins) break;
    obj = f_best;
    double back = a4;
    if (ibest == 2) {
      a2 = a4 - a2;
      back = a2;
    } else if (ibest == 3) {
      a3 = a4 - a3;
      back = a3;
    }
    alptot = alptot - back;
    for (std::size_t i = 0; i < n; ++i) x[i] = x[i] - back * s[i];
    const Array<double>& kept = ibest == 1 ? g1 : g2;
    for (std::size_t j = 0; j < m; ++j) g[j] = kept[j];
    break;
  }
  // [710]
  alp = alptot;
  if (report.at(5)) {
    report.line();
    report.line("     * * * END OF ONE-DIMENSIONAL SEARCH");
  }
}

}  // namespace conmin::detail
