// The whole state of one CONMIN run: COMMON /CNMN1/ (controls, OBJ, counters), COMMON /CONSAV/
// (the saved internals) and the work arrays of the legacy argument list, plus the coroutines that
// stand for the re-entrant routines. Internal header of the conmin library.
#pragma once

#include <array>
#include <conmin/options.hpp>
#include <conmin/solver.hpp>
#include <cstddef>
#include <functional>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "report.hpp"
#include "routine.hpp"
#include "work_arrays.hpp"

namespace conmin::detail {

/// The legacy single-precision literal `v` as the chosen build sees it: widened REAL*4
/// (as written) or the decimal constant as a double (promoted build).
double promoted_literal(float v);

struct State {
  State(ProblemSetup setup, Options options, std::ostream* report);

  /// Sizes and allocates the work arrays (two allocations), x/VLB/VUB/ISC/SCAL from the setup.
  void allocate_work_arrays(std::span<const double> x0, std::span<const double> lower,
                            std::span<const double> upper, std::span<const int> isc0);
  /// The caller's view of x: x itself without scaling, else the unscaled copy [950-960].
  std::span<const double> caller_x() const {
    return eff.nscal == 0 ? std::span<const double>(x) : std::span<const double>(x_out);
  }

  // ---- problem ---------------------------------------------------------------------------
  int ndv = 0, ncon = 0;
  int nside = 0;  // NSIDE: 1 when bounds were given
  int n1 = 0, n2 = 0, n3 = 0, n4 = 0, n5 = 0;
  Options given;  // the caller's options (restored on exit in the legacy code)
  Options eff;    // effective controls (the COMMON /CNMN1/ values in use)
  /// One substitution as the set-up notes it: literals only, so that noting allocates nothing;
  /// Solver::substitutions() turns the notes into Substitution records when asked.
  struct SubstitutionNote {
    const char* name;
    double given, used;
    const char* rule;
  };
  std::array<SubstitutionNote, 16> notes{};  // 14 controls of [50] and the two DABFUN rules
  std::size_t note_count = 0;
  void note_substitution(const char* name, double given_value, double used, const char* rule) {
    if (note_count < notes.size()) notes[note_count++] = {name, given_value, used, rule};
  }
  mutable std::vector<Substitution> substitutions;  // built from `notes` by substitution_list()
  const std::vector<Substitution>& substitution_list() const;
  Constants constants = Constants::single_literals;

  /// Marks a legacy single-precision literal at its use (conmin/README.md, quirk 12.1).
  double lit(float v) const {
    return constants == Constants::single_literals ? static_cast<double>(v) : promoted_literal(v);
  }

  // ---- COMMON /CNMN1/ scalars (controls live in `eff`) -----------------------------------
  double obj = 0;
  int nac = 0, info = 0, infog = 0, iter = 0;
  ResumePoint igoto = ResumePoint::not_started;

  // ---- work arrays (0-based; A is column-major with leading dimension ndv+2) --------------
  // All in two blocks allocated by the constructor (work_arrays.hpp). A is not cleared: its N3+1
  // columns are far more than a run uses and every entry is written before it is read (each
  // column by the gradient request, CNMN01 or the side-constraint rows, rows NDV+1 and NDV+2 by
  // CNMN05), as the legacy caller's array needs no clearing either.
  WorkArena<double> doubles;
  WorkArena<int> ints;
  Array<double> x, vlb, vub, g, scal, df, s, g1, g2, c, a;
  Array<int> isc, ic, ms1;
  std::vector<double> b;  // B grows to the largest subproblem seen (up to N3 x N3)
  double& A(int row, int col) { return a[static_cast<std::size_t>(col) * lda + row]; }
  double& B(int row, int col) { return b[static_cast<std::size_t>(col) * ldb + row]; }
  std::size_t lda = 0;
  std::size_t ldb = 0;  // NDB of the current direction subproblem (B is NDB x NDB)
  // Scratch of the direction subproblem (direction_kernels.hpp), grown on demand: a row-major
  // copy of A for B = -A'A and CNMN08's pivot multipliers.
  std::vector<double> gram_pack, pivot_multipliers;

  // ---- COMMON /CONSAV/ -------------------------------------------------------------------
  double dct = 0, dctl = 0, phi = 0, abobj = 0, cta = 0, ctam = 0, ctbm = 0, obj1 = 0;
  double slope = 0, dx = 0, dx1 = 0, fi = 0, xi = 0, dftdf1 = 0, alp = 0, fff = 0;
  double a1 = 0, a2 = 0, a3 = 0, a4 = 0, f1 = 0, f2 = 0, f3 = 0, f4 = 0;
  double cv1 = 0, cv2 = 0, cv3 = 0, cv4 = 0, app = 0;
  double alpca = 0, alpfes = 0, alpln = 0, alpmin = 0, alpnc = 0, alpsav = 0, alpsid = 0,
         alptot = 0;
  int jdir = 0, iobj = 0, kobj = 0, kcount = 0, nfeas = 0, mscal = 0, ncobj = 0, nvc = 0;
  int kount = 0, icount = 0, igood1 = 0, igood2 = 0, igood3 = 0, igood4 = 0, ibest = 0;
  int iii = 0, nlnc = 0;
  std::array<int, 2> ncal{0, 0};
  int nfeasct =
      0;  // a plain local of CONMIN, assigned only when NCON > 0 (conmin/README.md, quirk 12.5)
  double objd = 0;  // local of CONMIN kept across the convergence block

  // ---- reverse-communication bookkeeping -------------------------------------------------
  FrameCache frames;          // coroutine frames (declared before every Routine it serves)
  Routine main;               // the CONMIN coroutine
  Array<double> x_out;        // the caller's (unscaled) x when NSCAL != 0 (x itself otherwise)
  BoundedList<int> wanted;    // NFDG = 1: constraints whose gradients are wanted
  bool answered = true;       // the pending request has been answered
  Request pending = Request::finished;
  TerminationReason reason = TerminationReason::running;
  bool finished = false;
  std::vector<IterationRecord> history;
  bool record_history = true;  // Solver::keep_history
  IterationRecord last_good;
  BoundedList<int> final_active, final_violated, final_side;
  Report report;
  std::function<void(const IterationState&)> observer;  // Solver::set_observer (read-only hook)

  // ---- the routines ----------------------------------------------------------------------
  Routine run();                     // CONMIN
  Routine finite_difference();       // CNMN01
  void unconstrained_direction();    // CNMN02 (NCALC = jdir)
  Routine unconstrained_search();    // CNMN03
  void feasible_direction();         // CNMN05 (+ CNMN08)
  int solve_direction_lcp(int ndb);  // CNMN08, returns NER
  Routine constrained_search();      // CNMN06

  // pieces of CONMIN
  void apply_defaults();               // [50]
  void initialise_internals();         // [50-70]
  void enforce_bounds();               // [70-110]
  void initialise_scaling();           // [110-150]
  bool drop_inactive_after_no_move();  // [290-330]; false when nothing remains
  void rescale_variables();            // [340-350]
  void scale_gradients();              // [400-410]
  bool add_side_constraint_rows();     // [470-510]; false when NAC >= N3
  void limit_step();                   // [600-650]
  void update_alphax();                // [710-720]
  void prepare_request(Request r);     // [950-960]
  void finish(TerminationReason why);  // [810-940]
  void record_iteration();
  void notify(SolverEvent event) const;  // calls the observer, if any, with a snapshot
  IterationState snapshot(SolverEvent event) const;
  void compute_final_sets();
  void compute_wanted();
  void print_initial_information();       // [160-270]
  void print_active_and_violated();       // [420-470]
  void print_gradients();                 // [530-570]
  void print_iteration_end(double objb);  // [730-790]
  void print_final_information();         // [830-930]
  /// The point CNMN01 perturbs for variable i (0-based): the new value of y_i and its step DX.
  void finite_difference_step(std::size_t i, double base, double& x_new, double& step) const;
};

/// CNMN04: minimum of an interpolating polynomial at or after eps; mode is written back.
double interpolate_minimum(int& mode, double eps, double x1, double y1, double slope, double x2,
                           double y2, double x3, double y3, double x4, double y4);
/// CNMN07: first zero at or after eps of an interpolating polynomial; mode is written back.
double interpolate_zero(int& mode, double eps, double x1, double y1, double x2, double y2,
                        double x3, double y3);

}  // namespace conmin::detail
