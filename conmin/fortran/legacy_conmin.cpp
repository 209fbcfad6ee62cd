// The legacy entry point CALL CONMIN(X,VLB,VUB,G,SCAL,DF,A,S,G1,G2,B,C,ISC,IC,MS1,N1,...,N5)
// for unmodified Fortran programs, on top of the C++ reverse-communication Solver.
//
// The caller's arrays and the two COMMON blocks are the storage the legacy routine works in, so
// at every return this file copies the solver state out to them (X, G, DF, A, ..., /CNMN1/,
// /CONSAV/) and at every re-entry copies them back in: whatever the caller left there (OBJ and G
// after INFO = 1, DF and for NFDG = 1 NAC, IC and the columns of A after INFO = 2, a changed CT or
// ITMAX) is what the algorithm continues from, as in the legacy code. The one thing that is not
// in a COMMON block is the C++ coroutine frame (the legacy JGOTO and the locals of CNMN03/06);
// the run that owns it is named by the spare ISPACE(1..2) of /CONSAV/, so a program that saves
// and restores /CONSAV/ and /CNMN1/ to interleave two optimizations resumes the right one.
#include <algorithm>
#include <conmin/solver.hpp>
#include <exception>
#include <map>
#include <memory>
#include <ostream>
#include <string_view>
#include <string>
#include <vector>

#include "../src/line_buffer.hpp"
#include "../src/state.hpp"
#include "legacy_commons.hpp"

namespace conmin::detail {
/// Reaches the State behind a Solver (declared a friend in solver.hpp).
struct SolverAccess {
  static State& state(Solver& s) { return *s.state_; }
};
}  // namespace conmin::detail

namespace conmin::fortran {
namespace {

using detail::State;

/// One legacy run: its report stream and its solver.
struct Run {
  detail::LineBuffer buffer{[](std::string_view line) {
    conmin_fortran_put_line(line.data(), static_cast<int>(line.size()));
  }};
  std::ostream report{&buffer};
  std::unique_ptr<Solver> solver;
};

/// The caller's argument list, with the dimensions as the legacy routine declares them.
struct Arguments {
  double *x, *vlb, *vub, *g, *scal, *df, *a, *s, *g1, *g2, *b, *c;
  int *isc, *ic, *ms1;
  int n1, n2, n3, n4, n5;
};

constexpr int handle_check = 0x434E4D4E;  // "CNMN": marks ISPACE(2) as written by this library

std::map<int, std::unique_ptr<Run>>& runs() {
  static std::map<int, std::unique_ptr<Run>> table;
  return table;
}

[[noreturn]] void fatal(const std::string& message) {
  const std::string text = " CONMIN (libconmin_fortran): " + message;
  conmin_fortran_fatal(text.data(), static_cast<int>(text.size()));
}

std::size_t to_size(int n) { return n > 0 ? static_cast<std::size_t>(n) : 0; }

/// Copies `count` entries between a caller array and a State vector (direction by `in`).
template <class T>
void exchange(bool in, T* caller, detail::Array<T>& state, std::size_t count, std::size_t from = 0) {
  count = std::min(count, state.size());
  for (std::size_t k = from; k < count; ++k) {
    if (in)
      state[k] = caller[k];
    else
      caller[k] = state[k];
  }
}

/// A column-major matrix: the caller's leading dimension `ld_caller`, the State's `ld_state`.
template <class Vector>
void exchange_matrix(bool in, double* caller, std::size_t ld_caller, Vector& state,
                     std::size_t ld_state, std::size_t rows, std::size_t cols) {
  for (std::size_t col = 0; col < cols; ++col)
    for (std::size_t row = 0; row < rows; ++row) {
      double& here = state[col * ld_state + row];
      double& there = caller[col * ld_caller + row];
      if (in)
        here = there;
      else
        there = here;
    }
}

/// The design arrays of the argument list <-> the State. X is the caller's storage unless
/// NSCAL != 0; then the legacy code keeps the scaled X in C(1..NDV) and hands the unscaled X to
/// the caller [950-960], taking the scaled one back from C on re-entry [10].
void exchange_design(bool in, const Arguments& arg, State& st) {
  const auto ndv = to_size(st.ndv);
  if (st.eff.nscal == 0) {
    exchange(in, arg.x, st.x, ndv);
    if (!in) std::copy(st.x.begin(), st.x.end(), st.x_out.begin());
  } else {
    for (std::size_t i = 0; i < ndv; ++i) {
      if (in) {
        st.x[i] = arg.c[i];
      } else {
        arg.x[i] = st.x_out[i];
        if (!st.finished) arg.c[i] = st.x[i];  // on the final return C keeps the last scaled X
      }
    }
    exchange(in, arg.scal, st.scal, ndv);
  }
  if (st.nside != 0) {
    exchange(in, arg.vlb, st.vlb, ndv);
    exchange(in, arg.vub, st.vub, ndv);
  }
}

/// The work arrays (G, DF, A, ..., MS1) of the argument list <-> the State's. They are seeded
/// from the caller's arrays when a run starts, so that an entry the algorithm never writes keeps
/// what the caller had there, as with the legacy routine. B is not exchanged: CNMN05 builds and
/// CNMN08 consumes it within one call, so nothing of it lives across a return, and the caller's
/// B is left as it is.
void exchange_work(bool in, const Arguments& arg, State& st) {
  const auto ndv = to_size(st.ndv);
  exchange(in, arg.c, st.c, to_size(arg.n4), st.eff.nscal != 0 ? ndv : 0);
  const auto n2 = to_size(arg.n2);
  exchange(in, arg.g, st.g, n2);
  exchange(in, arg.g1, st.g1, n2);
  exchange(in, arg.g2, st.g2, n2);
  exchange(in, arg.isc, st.isc, n2);
  exchange(in, arg.df, st.df, ndv);
  exchange(in, arg.s, st.s, ndv + 1);
  const auto n3 = to_size(arg.n3);
  exchange(in, arg.ic, st.ic, n3);
  exchange(in, arg.ms1, st.ms1, to_size(arg.n5));
  exchange_matrix(in, arg.a, to_size(arg.n1), st.a, st.lda, ndv + 2, n3);
}

void exchange_arrays(bool in, const Arguments& arg, State& st) {
  exchange_design(in, arg, st);
  exchange_work(in, arg, st);
}

/// COMMON /CNMN1/ and /CONSAV/ <-> the State (the controls in use, OBJ, the flags, the saved
/// internals). NDV, NCON, NSIDE, IPRINT, NFDG, NSCAL and LINOBJ are read once at the start and
/// never written, as in the legacy code.
void exchange_commons(bool in, State& st) {
  Cnmn1& c = cnmn1_;
  Consav& v = consav_;
  auto both = [in](auto& common, auto& state) {
    if (in)
      state = common;
    else
      common = state;
  };
  both(c.delfun, st.eff.delfun);
  both(c.dabfun, st.eff.dabfun);
  both(c.fdch, st.eff.fdch);
  both(c.fdchm, st.eff.fdchm);
  both(c.ct, st.eff.ct);
  both(c.ctmin, st.eff.ctmin);
  both(c.ctl, st.eff.ctl);
  both(c.ctlmin, st.eff.ctlmin);
  both(c.alphax, st.eff.alphax);
  both(c.abobj1, st.eff.abobj1);
  both(c.theta, st.eff.theta);
  both(c.obj, st.obj);
  both(c.itmax, st.eff.itmax);
  both(c.itrm, st.eff.itrm);
  both(c.icndir, st.eff.icndir);
  both(c.nac, st.nac);
  both(c.info, st.info);
  both(c.infog, st.infog);
  both(c.iter, st.iter);
  if (!in) c.igoto = st.finished ? 0 : static_cast<int>(st.igoto);

  both(v.dct, st.dct);
  both(v.dctl, st.dctl);
  both(v.phi, st.phi);
  both(v.abobj, st.abobj);
  both(v.cta, st.cta);
  both(v.ctam, st.ctam);
  both(v.ctbm, st.ctbm);
  both(v.obj1, st.obj1);
  both(v.slope, st.slope);
  both(v.dx, st.dx);
  both(v.dx1, st.dx1);
  both(v.fi, st.fi);
  both(v.xi, st.xi);
  both(v.dftdf1, st.dftdf1);
  both(v.alp, st.alp);
  both(v.fff, st.fff);
  both(v.a1, st.a1);
  both(v.a2, st.a2);
  both(v.a3, st.a3);
  both(v.a4, st.a4);
  both(v.f1, st.f1);
  both(v.f2, st.f2);
  both(v.f3, st.f3);
  both(v.f4, st.f4);
  both(v.cv1, st.cv1);
  both(v.cv2, st.cv2);
  both(v.cv3, st.cv3);
  both(v.cv4, st.cv4);
  both(v.app, st.app);
  both(v.alpca, st.alpca);
  both(v.alpfes, st.alpfes);
  both(v.alpln, st.alpln);
  both(v.alpmin, st.alpmin);
  both(v.alpnc, st.alpnc);
  both(v.alpsav, st.alpsav);
  both(v.alpsid, st.alpsid);
  both(v.alptot, st.alptot);
  both(v.jdir, st.jdir);
  both(v.iobj, st.iobj);
  both(v.kobj, st.kobj);
  both(v.kcount, st.kcount);
  both(v.ncal[0], st.ncal[0]);
  both(v.ncal[1], st.ncal[1]);
  both(v.nfeas, st.nfeas);
  both(v.mscal, st.mscal);
  both(v.ncobj, st.ncobj);
  both(v.nvc, st.nvc);
  both(v.kount, st.kount);
  both(v.icount, st.icount);
  both(v.igood1, st.igood1);
  both(v.igood2, st.igood2);
  both(v.igood3, st.igood3);
  both(v.igood4, st.igood4);
  both(v.ibest, st.ibest);
  both(v.iii, st.iii);
  both(v.nlnc, st.nlnc);
}

/// [50] The legacy routine saves the caller's controls in DM1..DM12/IDM1..IDM3 (DM8 takes the
/// PHI left in /CONSAV/ by a previous run) and restores them on exit [940].
void save_controls() {
  const Cnmn1& c = cnmn1_;
  Consav& v = consav_;
  v.idm1 = c.itrm;
  v.idm2 = c.itmax;
  v.idm3 = c.icndir;
  const double saved[12] = {c.delfun, c.dabfun, c.ct,    c.ctmin, c.ctl,    c.ctlmin,
                            c.theta,  v.phi,    c.fdch,  c.fdchm, c.abobj1, c.alphax};
  std::copy(std::begin(saved), std::end(saved), std::begin(v.dm));
}

void restore_controls() {
  Cnmn1& c = cnmn1_;
  Consav& v = consav_;
  c.itrm = v.idm1;
  c.itmax = v.idm2;
  c.icndir = v.idm3;
  c.delfun = v.dm[0];
  c.dabfun = v.dm[1];
  c.ct = v.dm[2];
  c.ctmin = v.dm[3];
  c.ctl = v.dm[4];
  c.ctlmin = v.dm[5];
  c.theta = v.dm[6];
  v.phi = v.dm[7];
  c.fdch = v.dm[8];
  c.fdchm = v.dm[9];
  c.abobj1 = v.dm[10];
  c.alphax = v.dm[11];
}

/// A new run from the caller's COMMON /CNMN1/ and arrays (IGOTO = 0).
std::unique_ptr<Run> start_run(const Arguments& arg) {
  const Cnmn1& c = cnmn1_;
  if (c.ndv < 1) fatal("NDV (COMMON /CNMN1/) must be >= 1, got " + std::to_string(c.ndv));
  if (c.ncon < 0) fatal("NCON (COMMON /CNMN1/) must be >= 0, got " + std::to_string(c.ncon));
  const int dims[5] = {arg.n1, arg.n2, arg.n3, arg.n4, arg.n5};
  for (int k = 0; k < 5; ++k)
    if (dims[k] < 1)
      fatal("N" + std::to_string(k + 1) + " (argument " + std::to_string(16 + k) +
            " of CONMIN) must be >= 1, got " + std::to_string(dims[k]));
  if (c.iprint < 0 || c.iprint > 5)
    fatal("IPRINT (COMMON /CNMN1/) must be in 0..5, got " + std::to_string(c.iprint));
  const auto ndv = to_size(c.ndv);
  ProblemSetup setup;
  setup.ndv = c.ndv;
  setup.ncon = c.ncon;
  setup.x0.assign(arg.x, arg.x + ndv);
  if (c.nside != 0) {
    setup.lower.assign(arg.vlb, arg.vlb + ndv);
    setup.upper.assign(arg.vub, arg.vub + ndv);
  }
  setup.isc.assign(arg.isc, arg.isc + to_size(c.ncon));
  Options o;
  o.iprint = c.iprint;
  o.itmax = c.itmax;
  o.icndir = c.icndir;
  o.nscal = c.nscal;
  o.nfdg = c.nfdg;
  o.linobj = c.linobj;
  o.itrm = c.itrm;
  o.fdch = c.fdch;
  o.fdchm = c.fdchm;
  o.ct = c.ct;
  o.ctmin = c.ctmin;
  o.ctl = c.ctl;
  o.ctlmin = c.ctlmin;
  o.theta = c.theta;
  o.delfun = c.delfun;
  o.dabfun = c.dabfun;
  o.alphax = c.alphax;
  o.abobj1 = c.abobj1;
  if (c.nscal < 0) o.scal.assign(arg.scal, arg.scal + ndv);
  o.n1 = arg.n1;
  o.n2 = arg.n2;
  o.n3 = arg.n3;
  o.n4 = arg.n4;
  o.n5 = arg.n5;
  auto run = std::make_unique<Run>();
  try {
    run->solver = std::make_unique<Solver>(std::move(setup), std::move(o), &run->report);
  } catch (const std::exception& e) {
    fatal(e.what());
  }
  exchange_work(true, arg, detail::SolverAccess::state(*run->solver));
  return run;
}

int new_handle() {
  static int last = 0;
  do {
    last = last == 0x3FFFFFFF ? 1 : last + 1;
  } while (runs().count(last) != 0);
  return last;
}

void legacy_conmin(const Arguments& arg) {
  Consav& v = consav_;
  Run* run = nullptr;
  int handle = 0;
  if (cnmn1_.igoto == 0) {
    const bool unbounded_linear =
        cnmn1_.linobj != 0 && cnmn1_.ncon <= 0 && cnmn1_.nside == 0;  // [40]: nothing saved
    if (!unbounded_linear) save_controls();
    handle = new_handle();
    run = runs().emplace(handle, start_run(arg)).first->second.get();
  } else {
    handle = v.ispace[0];
    const auto found = runs().find(handle);
    if ((v.ispace[1] ^ handle) != handle_check || found == runs().end())
      fatal("called with IGOTO = " + std::to_string(cnmn1_.igoto) +
            " but COMMON /CONSAV/ names no run in progress (start a run with IGOTO = 0)");
    run = found->second.get();
    State& st = detail::SolverAccess::state(*run->solver);
    exchange_commons(true, st);
    exchange_arrays(true, arg, st);
    st.answered = true;  // OBJ, G, DF, NAC/IC/A are in place: the request is answered
  }
  Solver& solver = *run->solver;
  State& st = detail::SolverAccess::state(solver);
  try {
    solver.next();
  } catch (const std::exception& e) {
    fatal(e.what());
  }
  if (st.reason == TerminationReason::linear_unconstrained) {
    // [40] returns before anything is initialised: only the message was printed.
    run->buffer.flush_line();
    runs().erase(handle);
    return;
  }
  exchange_commons(false, st);
  exchange_arrays(false, arg, st);
  if (st.finished) {
    // [850-870] The final print leaves CTA at the thickness of the last constraint.
    if (st.eff.iprint != 0 && st.nac < st.n3 && st.ncon > 0)
      v.cta = st.isc[static_cast<std::size_t>(st.ncon - 1)] > 0 ? st.ctbm : st.ctam;
    restore_controls();
    run->buffer.flush_line();
    runs().erase(handle);
    v.ispace[0] = 0;
    v.ispace[1] = 0;
    return;
  }
  v.ispace[0] = handle;
  v.ispace[1] = handle ^ handle_check;
}

}  // namespace
}  // namespace conmin::fortran

/// SUBROUTINE CONMIN(X,VLB,VUB,G,SCAL,DF,A,S,G1,G2,B,C,ISC,IC,MS1,N1,N2,N3,N4,N5) as gfortran
/// calls it: every argument by reference, A(N1,N3), B(N3,N3), double precision reals.
extern "C" void conmin_(double* x, double* vlb, double* vub, double* g, double* scal, double* df,
                        double* a, double* s, double* g1, double* g2, double* b, double* c,
                        int* isc, int* ic, int* ms1, const int* n1, const int* n2, const int* n3,
                        const int* n4, const int* n5) {
  conmin::fortran::legacy_conmin({x, vlb, vub, g, scal, df, a, s, g1, g2, b, c, isc, ic, ms1, *n1,
                                  *n2, *n3, *n4, *n5});
}
