// The CONMIN driver: the state machine of the legacy CONMIN subroutine, as a coroutine that
// co_yields its reverse-communication requests (the IGOTO resume points 1..5). Label numbers of
// the legacy source are given in brackets.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <span>
#include <string>

#include "state.hpp"

namespace conmin::detail {

namespace {

void print_banner(Report& r) {
  r.line("1");
  r.blank_lines(3);
  const std::string stars = "            * * * * * * * * * * * * * * * * * * * * * * * * * * * ";
  const std::string empty = "            *                                                   *";
  r.line(stars);
  r.line(empty);
  r.line("            *                    C O N M I N                    *");
  r.line(empty);
  r.line("            *                FORTRAN PROGRAM FOR                *");
  r.line(empty);
  r.line("            *         CONSTRAINED FUNCTION MINIMIZATION         *");
  r.line(empty);
  r.line(stars);
}

}  // namespace

void State::prepare_request(Request r) {
  // [950-960]: the caller always sees unscaled variables, x_i = y_i * SCAL_i; without scaling
  // that is x itself (caller_x()), as the legacy caller reads X in place.
  if (eff.nscal != 0)
    for (std::size_t i = 0; i < static_cast<std::size_t>(ndv); ++i) x_out[i] = x[i] * scal[i];
  pending = r;
  answered = false;
}

Routine State::run() {
  const auto n = static_cast<std::size_t>(ndv);
  if (report.at(1)) print_banner(report);
  if (!(eff.linobj == 0 || (ncon > 0 || nside > 0))) {
    // [40] Totally unconstrained with a linear objective: unbounded, nothing is done.
    if (report.always()) {
      report.blank_lines(3);
      report.line("     A COMPLETELY UNCONSTRAINED FUNCTION WITH A LINEAR OBJECTIVE IS SPECIFIED");
      report.line();
      report.line("          LINOBJ =" + fortran_i(eff.linobj, 5));
      report.line("          NCON   =" + fortran_i(ncon, 5));
      report.line("          NSIDE  =" + fortran_i(nside, 5));
      report.line();
      report.line("     CONTROL RETURNED TO CALLING PROGRAM");
    }
    reason = TerminationReason::linear_unconstrained;
    finished = true;
    igoto = ResumePoint::finished;
    std::copy(x.begin(), x.end(), x_out.begin());
    co_return;
  }
  apply_defaults();
  initialise_internals();
  enforce_bounds();
  initialise_scaling();

  // [150] Initial function and constraint values.
  info = 1;
  ncal[0] = 1;
  igoto = ResumePoint::after_initial_evaluation;
  prepare_request(Request::evaluate);
  co_yield Request::evaluate;

  // [160]
  obj1 = obj;
  if (eff.dabfun <= 0.) {
    const double used = lit(.001f) * std::abs(obj);
    note_substitution("DABFUN", eff.dabfun, used, "DABFUN <= 0 -> 0.001*ABS(OBJ0)");
    eff.dabfun = used;
  }
  if (eff.dabfun < 1.0e-10) {
    note_substitution("DABFUN", eff.dabfun, 1.0e-10, "DABFUN < 1e-10 -> 1e-10");
    eff.dabfun = 1.0e-10;
  }
  if (report.at(1)) print_initial_information();
  if (report.at(2)) report.line(" ");
  record_iteration();

  // ********************  BEGIN MINIMIZATION  ************************
  for (;;) {
    // [280]
    ++iter;
    if (eff.abobj1 < lit(.0001f)) eff.abobj1 = lit(.0001f);
    if (eff.abobj1 > lit(.2f)) eff.abobj1 = lit(.2f);
    if (eff.alphax > 1.) eff.alphax = 1.;
    if (eff.alphax < lit(.001f)) eff.alphax = lit(.001f);
    if (report.at(3)) {
      report.blank_lines(4);
      report.line("     BEGIN ITERATION NUMBER" + fortran_i(iter, 5));
    }
    if (report.at(4) && ncon > 0) {
      report.line();
      report.line("     CT =" + fortran_e(eff.ct, 14, 5) +
                  "     CTL =" + fortran_e(eff.ctl, 14, 5) + "     PHI =" + fortran_e(phi, 14, 5));
    }
    cta = std::abs(eff.ct);
    if (ncobj != 0) {
      // [290-330] No move on the last iteration: reuse the gradients with a pruned active set.
      drop_inactive_after_no_move();
    } else {
      // [340-360]
      rescale_variables();
      ++mscal;
      nac = 0;
      // Gradients of the objective and the active constraints.
      info = 2;
      ++ncal[1];
      if (eff.nfdg == 1) {
        igoto = ResumePoint::after_user_gradient;
        compute_wanted();
        prepare_request(Request::gradient);
        co_yield Request::gradient;
      } else {
        igoto = ResumePoint::in_finite_difference;
        for (Routine cnmn01 = finite_difference(); cnmn01.resume();) {
          prepare_request(cnmn01.request());
          co_yield cnmn01.request();
        }
      }
      // [390]
      info = 1;
      if (nac >= n3) {
        finish(TerminationReason::active_set_overflow);
        co_return;
      }
      if (eff.nscal != 0 && eff.nfdg != 0) scale_gradients();
    }
    // [420]
    if (report.at(3) && ncon > 0) print_active_and_violated();
    // [470-510]
    if (!add_side_constraint_rows()) {
      finish(TerminationReason::active_set_overflow);
      co_return;
    }
    if (report.at(4)) print_gradients();
    notify(SolverEvent::gradients);

    // ******************  DETERMINE SEARCH DIRECTION *******************
    alp = 1.0e+20;
    bool constrained = nac > 0;
    bool no_move = false;
    if (constrained) {
      // [580] Usable-feasible direction.
      kcount = 0;
      jdir = 0;
      phi = 10. * phi;
      if (phi > 1000.) phi = 1000.;
      feasible_direction();
      if (nac == 0) {
        constrained = false;  // every active constraint had a zero gradient: [575]
      } else {
        if (report.at(3)) {
          report.line();
          report.line("     PUSH-OFF FACTORS, (THETA(I), I=1,NAC)");
          std::vector<double> thetas(static_cast<std::size_t>(nac));
          for (int k = 0; k < nac; ++k) thetas[static_cast<std::size_t>(k)] = A(ndv, k);
          report.numbered(thetas);
          report.line();
          report.line("     CONSTRAINT PARAMETER, BETA =" + fortran_e(s[n], 14, 5));
        }
        // [600]
        if (s[n] < 1.0e-6 && nvc == 0) {
          no_move = true;
        } else if (nvc > 0) {
          // Find alpha to obtain a feasible design [600-620].
          alp = -1.;
          for (int k = 0; k < nac; ++k) {
            const int nci = ic[static_cast<std::size_t>(k)];
            const double c1 = g[static_cast<std::size_t>(nci - 1)];
            const double ctc = isc[static_cast<std::size_t>(nci - 1)] > 0 ? ctbm : ctam;
            if (c1 <= ctc) continue;
            double alp1 = 0.;
            for (int i = 0; i < ndv; ++i) alp1 = alp1 + s[static_cast<std::size_t>(i)] * A(i, k);
            alp1 = alp1 * A(ndv + 1, k);
            if (std::abs(alp1) < 1.0e-20) continue;
            alp1 = -c1 / alp1;
            if (alp1 > alp) alp = alp1;
          }
        }
      }
    }
    if (!constrained) {
      // [575] Unconstrained: steepest descent or Fletcher-Reeves.
      nvc = 0;
      nfeas = 0;
      ++kcount;
      if (kcount > eff.icndir || iobj == 2) kcount = 1;
      if (kcount == 1) jdir = 0;
      unconstrained_direction();
    }
    if (no_move) notify(SolverEvent::direction);
    if (!no_move) {
      limit_step();  // [630-660]
      notify(SolverEvent::direction);
      if (ncon > 0 || nside > 0) {
        // [680-690] CNMN06
        igoto = ResumePoint::in_constrained_search;
        for (Routine cnmn06 = constrained_search(); cnmn06.resume();) {
          prepare_request(cnmn06.request());
          co_yield cnmn06.request();
        }
        if (nac == 0) jdir = 1;
      } else {
        // [670] CNMN03
        igoto = ResumePoint::in_unconstrained_search;
        for (Routine cnmn03 = unconstrained_search(); cnmn03.resume();) {
          prepare_request(cnmn03.request());
          co_yield cnmn03.request();
        }
        jdir = 1;
      }
    }

    // [700-720] Update ALPHAX.
    if (alp > 1.0e+19) alp = 0.;
    update_alphax();
    ++ncobj;
    objd = obj1 - obj;
    double objb = std::abs(objd);
    if (objb < 1.0e-10) objb = 0.;
    if (nac == 0 || objb > 0.) ncobj = 0;
    if (ncobj > 1) ncobj = 0;
    print_iteration_end(objb);
    record_iteration();
    notify(SolverEvent::iteration);

    // [800-808] Feasibility check (the 1981/1994 fix).
    if (ncon > 0) {
      nfeasct = 10;
      bool infeasible = false;
      for (int j = 0; j < ncon; ++j) {
        const double c1 = isc[static_cast<std::size_t>(j)] > 0 ? ctbm : ctam;
        if (g[static_cast<std::size_t>(j)] <= c1) continue;
        ++nfeas;
        infeasible = true;
        break;
      }
      if (!infeasible) {
        if (nfeas > 0) eff.abobj1 = lit(.05f);  // dead store (conmin/README.md, quirk 12.20)
        nfeas = 0;
        phi = 5.;
      }
      if (nfeas >= nfeasct) {
        finish(TerminationReason::infeasible_limit);
        co_return;
      }
    }
    // Convergence checks.
    if (iter >= eff.itmax) {
      finish(TerminationReason::iteration_limit);
      co_return;
    }
    objb = std::abs(objd);
    ++kobj;
    if (objb >= eff.dabfun || nfeas > 0) kobj = 0;
    if (std::abs(obj1) > 1.0e-10) objd = objd / std::abs(obj1);
    eff.abobj1 = .5 * (std::abs(abobj) + std::abs(objd));
    abobj = std::abs(objd);
    ++iobj;
    if (nvc > 0 || objd >= eff.delfun) iobj = 0;
    if (iobj >= eff.itrm || kobj >= eff.itrm) {
      finish(iobj >= eff.itrm ? TerminationReason::relative_change
                              : TerminationReason::absolute_change);
      co_return;
    }
    obj1 = obj;
    // Reduce CT if the objective is changing slowly.
    if (iobj < 1 || nac == 0) continue;
    eff.ct = dct * eff.ct;
    eff.ctl = eff.ctl * dctl;
    if (std::abs(eff.ct) < eff.ctmin) eff.ct = -eff.ctmin;
    if (std::abs(eff.ctl) < eff.ctlmin) eff.ctl = -eff.ctlmin;
  }
}

bool State::drop_inactive_after_no_move() {
  // [290] The side-constraint rows are always the last entries.
  const int nnac = nac;
  for (int k = 0; k < nnac; ++k)
    if (ic[static_cast<std::size_t>(k)] > ncon) --nac;
  if (nac <= 0) return false;
  // [300-330] Drop constraints no longer active, re-examining the same position after a shift.
  const int rows = ndv + 2;
  int k = 0;
  while (k < nac) {
    const int nic = ic[static_cast<std::size_t>(k)];
    const double ct1 = isc[static_cast<std::size_t>(nic - 1)] > 0 ? eff.ctl : eff.ct;
    if (g[static_cast<std::size_t>(nic - 1)] > ct1) {
      ++k;
      continue;
    }
    --nac;
    if (k + 1 > nac) return nac > 0;
    for (int kk = k; kk < nac; ++kk) {
      for (int r = 0; r < rows; ++r) A(r, kk) = A(r, kk + 1);
      ic[static_cast<std::size_t>(kk)] = ic[static_cast<std::size_t>(kk) + 1];
    }
  }
  return nac > 0;
}

void State::rescale_variables() {
  // [340-350]
  if (mscal < eff.nscal || eff.nscal == 0) return;
  if (eff.nscal < 0 && kcount < eff.icndir) return;
  mscal = 0;
  kcount = 0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(ndv); ++i) {
    double si = scal[i];
    const double xi_unscaled = si * x[i];
    const double sib = si;
    if (eff.nscal > 0) si = std::abs(xi_unscaled);
    if (si < 1.0e-10) continue;
    scal[i] = si;
    si = 1. / si;
    x[i] = xi_unscaled * si;
    if (nside == 0) continue;
    vlb[i] = sib * si * vlb[i];
    vub[i] = sib * si * vub[i];
  }
  if (!report.at(4) || (eff.nscal < 0 && iter > 1)) return;
  report.line();
  report.line("     NEW SCALING VECTOR (SCAL)");
  report.values(scal, 3, 7, 13, 4);
}

void State::scale_gradients() {
  // [400-410] Gradients the caller supplied are with respect to x; convert to y.
  for (std::size_t i = 0; i < static_cast<std::size_t>(ndv); ++i) df[i] = df[i] * scal[i];
  if (eff.nfdg == 2 || nac == 0) return;
  for (int j = 0; j < ndv; ++j) {
    const double scj = scal[static_cast<std::size_t>(j)];
    for (int k = 0; k < nac; ++k) A(j, k) = A(j, k) * scj;
  }
}

bool State::add_side_constraint_rows() {
  // [470-510] Active side constraints become rows -e_i (lower) and +e_i (upper), ISC = 1.
  if (nside == 0) return true;
  int mcn1 = ncon;
  // MS1(1..M1) lists the bounds in the order their rows are added (read by the gradient print).
  std::size_t listed = 0;
  for (int i = 0; i < ndv; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const double xi_now = x[ui];
    for (int upper = 0; upper < 2; ++upper) {
      const double xid = upper ? vub[ui] : vlb[ui];
      double x12 = std::abs(xid);
      if (x12 < 1.) x12 = 1.;
      const double gi = upper ? (xi_now - xid) / x12 : (xid - xi_now) / x12;
      if (gi < -1.0e-6) continue;
      ms1[listed++] = upper ? i + 1 : -(i + 1);
      ++nac;
      if (nac >= n3) return false;
      ++mcn1;
      const int col = nac - 1;
      for (int r = 0; r < ndv; ++r) A(r, col) = 0.;
      A(i, col) = upper ? 1. : -1.;
      ic[static_cast<std::size_t>(col)] = mcn1;
      g[static_cast<std::size_t>(mcn1 - 1)] = gi;
      isc[static_cast<std::size_t>(mcn1 - 1)] = 1;
    }
  }
  if (report.at(3)) {
    report.line();
    report.line("     THERE ARE" + fortran_i(static_cast<long>(listed), 5) +
                " ACTIVE SIDE CONSTRAINTS");
    if (listed > 0) {
      report.line("     DECISION VARIABLES AT LOWER OR UPPER BOUNDS (MINUS INDICATES LOWER BOUND)");
      report.integers(std::span<const int>(ms1.data(), listed));
    }
  }
  return true;
}

void State::limit_step() {
  const auto n = static_cast<std::size_t>(ndv);
  // [630] Limit the change of the objective to ABOBJ1*OBJ.
  double alp1 = 1.0e+20;
  double si = std::abs(obj);
  if (si < lit(.01f)) si = lit(.01f);
  if (std::abs(slope) > 1.0e-20) alp1 = eff.abobj1 * si / slope;
  alp1 = std::abs(alp1);
  if (nvc > 0) alp1 = 10. * alp1;
  if (alp1 < alp) alp = alp1;
  // Limit the change of each variable to ALPHAX.
  double alp11 = 1.0e+20;
  for (std::size_t i = 0; i < n; ++i) {
    const double sa = std::abs(s[i]);
    const double xa = std::abs(x[i]);
    if (sa < 1.0e-10 || xa < lit(0.1f)) continue;
    const double limit = eff.alphax * xa / sa;
    if (limit < alp11) alp11 = limit;
  }
  if (nvc > 0) alp11 = 10. * alp11;
  if (alp11 < alp) alp = alp11;
  if (alp > 1.0e+20) alp = 1.0e+20;
  if (alp <= 1.0e-20) alp = 1.0e-20;
  if (!report.at(3)) return;
  report.line();
  report.line("     SEARCH DIRECTION (S-VECTOR)");
  report.numbered(std::span<const double>(s.data(), n));
  report.line();
  report.line("     ONE-DIMENSIONAL SEARCH");
  report.line("     INITIAL SLOPE =" + fortran_e(slope, 12, 4) +
              "  PROPOSED ALPHA =" + fortran_e(alp, 12, 4));
}

void State::update_alphax() {
  // [710-720] ALPHAX becomes the average of the largest relative change and ALPHAX.
  double alp11 = 0.;
  for (std::size_t i = 0; i < static_cast<std::size_t>(ndv); ++i) {
    const double si = std::abs(s[i]);
    const double xa = std::abs(x[i]);
    if (xa < 1.0e-10) continue;
    const double alp1 = alp * si / xa;
    if (alp1 > alp11) alp11 = alp1;
  }
  alp11 = .5 * (alp11 + eff.alphax);
  const double alp12 = 5. * eff.alphax;
  if (alp11 > alp12) alp11 = alp12;
  eff.alphax = alp11;
}

void State::compute_wanted() {
  // The rule the caller applies at an NFDG = 1 gradient request (the same as CNMN01's).
  wanted.clear();
  for (int j = 0; j < ncon; ++j) {
    const double gj = g[static_cast<std::size_t>(j)];
    if (gj < eff.ct) continue;
    if (isc[static_cast<std::size_t>(j)] > 0 && gj < eff.ctl) continue;
    wanted.push_back(j);
  }
}

void State::record_iteration() {
  // The last accepted iterate is always kept (abort() returns it); its vectors are reused, so
  // this allocates only at iteration 0. The history copies it only when it is being recorded.
  IterationRecord& r = last_good;
  r.iter = iter;
  r.obj = obj;
  r.x.resize(static_cast<std::size_t>(ndv));
  if (eff.nscal == 0)
    std::copy(x.begin(), x.end(), r.x.begin());
  else
    for (std::size_t i = 0; i < r.x.size(); ++i) r.x[i] = scal[i] * x[i];
  r.g.resize(static_cast<std::size_t>(ncon));
  std::copy(g.begin(), g.begin() + ncon, r.g.begin());
  r.alpha = iter == 0 ? 0. : alp;
  r.active = iter == 0 ? 0 : nac;
  r.violated = iter == 0 ? 0 : nvc;
  r.objective_calls = ncal[0];
  if (record_history) history.push_back(r);
}

}  // namespace conmin::detail
