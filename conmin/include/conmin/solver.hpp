// The reverse-communication CONMIN (the legacy CONMIN subroutine with IGOTO/INFO): the caller
// owns the analysis; the solver asks for function values or gradients and keeps all of its state
// (COMMON /CNMN1/, /CONSAV/ and the work arrays) inside one object, so solvers run side by side.
#pragma once

#include <conmin/options.hpp>
#include <functional>
#include <iosfwd>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace conmin {

/// The static description of the problem handed to the solver.
struct ProblemSetup {
  int ndv = 0;                ///< NDV: number of design variables (>= 1)
  int ncon = 0;               ///< NCON: number of constraints g_j <= 0 (>= 0)
  std::vector<double> x0;     ///< X: start point (size NDV)
  std::vector<double> lower;  ///< VLB (size NDV), or empty together with `upper` (NSIDE = 0)
  std::vector<double> upper;  ///< VUB (size NDV), or empty (NSIDE = 0)
  std::vector<int> isc;       ///< ISC (size NCON, or empty = all 0): > 0 marks a linear constraint
};

/// What the solver wants next (the legacy INFO on return with IGOTO != 0).
enum class Request {
  finished,  ///< IGOTO = 0: x(), obj(), g() are the final values
  evaluate,  ///< INFO = 1: compute OBJ and G(1..NCON) at x(), then set_values()
  gradient,  ///< INFO = 2: compute DF at x() (and, NFDG = 1, the wanted constraint gradients),
             ///< then set_gradient()
};

/// The legacy resume points (IGOTO 1..5) of the CONMIN state machine, for diagnostics.
enum class ResumePoint {
  not_started = 0,               ///< IGOTO = 0 on entry
  after_initial_evaluation = 1,  ///< [160]
  after_user_gradient = 2,       ///< [390], NFDG = 1
  in_finite_difference = 3,      ///< [380], CNMN01 (JGOTO 1: DF of NFDG = 2; JGOTO 2: a FD point)
  in_unconstrained_search = 4,   ///< [670], CNMN03 (its JGOTO 1..7)
  in_constrained_search = 5,     ///< [690], CNMN06 (its JGOTO 1..3)
  finished = 6,
};

/// Why the run stopped. The legacy code can satisfy several tests at once; this is the test that
/// actually ended the run (the report lists every criterion that holds, as the legacy print does).
enum class TerminationReason {
  running,               ///< not finished yet
  iteration_limit,       ///< ITER >= ITMAX
  relative_change,       ///< ABS(1-OBJ(I-1)/OBJ(I)) < DELFUN for ITRM iterations
  absolute_change,       ///< ABS(OBJ(I)-OBJ(I-1)) < DABFUN for ITRM iterations
  infeasible_limit,      ///< NFEASCT (10) consecutive iterations without a feasible design
  active_set_overflow,   ///< NAC >= N3 (dimension N3 too small)
  unbounded_objective,   ///< OBJ <= -1e40 on entry
  linear_unconstrained,  ///< LINOBJ != 0 with NCON = 0 and no bounds: unbounded, nothing done
  analysis_failed,       ///< the caller reported a non-finite value or aborted with this reason
  aborted,               ///< the caller called abort() (other reason)
};

/// The reason in words ("iteration limit (ITMAX)", ...).
std::string to_string(TerminationReason reason);

/// One completed iteration (iteration 0 is the start point after the initial evaluation).
struct IterationRecord {
  int iter = 0;             ///< ITER
  double obj = 0;           ///< OBJ after the iteration
  std::vector<double> x;    ///< X (unscaled) after the iteration
  std::vector<double> g;    ///< G(1..NCON) after the iteration
  double alpha = 0;         ///< the step ALP taken (0 for a no-move iteration)
  int active = 0;           ///< NAC used for the direction (constraints + side rows)
  int violated = 0;         ///< NVC of the direction subproblem
  int objective_calls = 0;  ///< NCAL(1) so far
};

/// The moments of an iteration at which an observer is told (Solver::set_observer). Observing
/// never changes the run: the observer gets a copy of the state.
enum class SolverEvent {
  gradients,  ///< DF and the active constraint gradients are known ([470-510] done)
  direction,  ///< the search direction S and the proposed step are known (before the line search)
  iteration,  ///< the iteration is complete: history().back() is its record
};

/// How the search direction of an iteration was found.
enum class DirectionKind {
  none,              ///< not determined yet
  steepest_descent,  ///< CNMN02 with JDIR = 0: S = -DF
  conjugate,         ///< CNMN02 with JDIR = 1: Fletcher-Reeves S = -DF + beta*S_old
  feasible,          ///< CNMN05: Zoutendijk's usable-feasible direction (active constraints)
};

/// What the solver knows about the current iteration, in the caller's (unscaled) variables:
/// a gradient d/dx_i = (d/dy_i) / SCAL_i, a direction component dx_i = SCAL_i * S_i.
struct IterationState {
  SolverEvent event = SolverEvent::gradients;
  int iter = 0;                    ///< ITER
  std::vector<double> x;           ///< X
  double obj = 0;                  ///< OBJ
  std::vector<double> g;           ///< G(1..NCON)
  std::vector<double> df;          ///< DF, objective gradient (gradients/direction events)
  /// The active set IC(1..NAC), 1-based: j <= NCON is constraint j, j > NCON a side-constraint
  /// row; `side` lists those bounds as -(i+1) (lower bound of x_i) or +(i+1) (upper bound).
  std::vector<int> active;
  std::vector<int> side;
  /// Gradients of the active rows (gradients event; NDV entries each), in IC order.
  std::vector<std::vector<double>> active_gradients;
  DirectionKind direction_kind = DirectionKind::none;  ///< direction event
  std::vector<double> direction;  ///< the direction S as a change of x (direction event)
  double slope = 0;               ///< SLOPE = S . DF (scaled variables)
  double proposed_alpha = 0;      ///< ALP after the step limits (direction event)
  std::vector<double> push_off;   ///< THETA(1..NAC) of CNMN05 (feasible direction)
  double beta = 0;                ///< CNMN05's BETA (S(NDV+1)): the feasibility margin found
  int violated = 0;               ///< NVC: active constraints violated beyond CTMIN/CTLMIN
  bool no_move = false;           ///< BETA < 1e-6 with NVC = 0: the iteration does not move
  int kcount = 0;                 ///< KCOUNT: unconstrained iterations since the last restart
  int slow_progress = 0;          ///< IOBJ: iterations with a relative change below DELFUN
  double ct = 0, ctl = 0;         ///< CT, CTL in use this iteration
  double ctam = 0, ctbm = 0;      ///< |CTMIN|, |CTLMIN|: the violation thresholds
  double alpha = 0;               ///< ALP taken (iteration event)
  std::vector<double> scal;       ///< SCAL (1 when NSCAL = 0)
};

namespace detail {
struct State;         // the whole run state (conmin/src/state.hpp)
struct SolverAccess;  // the legacy COMMON-block binding (conmin/fortran) reads and writes State
}  // namespace detail

/// Reverse-communication CONMIN.
///
///   conmin::Solver s(setup, options, &std::cout);
///   for (auto r = s.next(); r != conmin::Request::finished; r = s.next()) {
///     if (r == conmin::Request::evaluate) { ... s.set_values(f, g); }
///     else { ... s.set_gradient(df, dg_of_wanted); }
///   }
///
/// x() is always in the caller's (unscaled) variables. Indices are 0-based in this API.
/// Throws std::invalid_argument from the constructor for inconsistent sizes; set_* throw
/// std::invalid_argument when called out of protocol (wrong request, wrong sizes).
class Solver {
 public:
  /// `report`, if not null, receives the legacy printed report at options.iprint (1..5).
  Solver(ProblemSetup setup, Options options, std::ostream* report = nullptr);
  ~Solver();
  Solver(Solver&&) noexcept;
  Solver& operator=(Solver&&) noexcept;
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  /// Runs the algorithm until it needs something (or finishes). Call again after answering.
  Request next();

  /// Whether history() gets a record (a copy of x and G) of every iteration from now on; on by
  /// default. Off, the loop makes no per-iteration copy beyond last_good().
  void keep_history(bool keep);

  // --- the current request ------------------------------------------------------------------
  std::span<const double> x() const;     ///< the point to evaluate / the current point (unscaled)
  bool finite_difference_point() const;  ///< INFOG = 1: x() is a finite-difference perturbation
  /// NFDG = 1 gradient request: the constraints j (0-based) whose gradients are wanted, by the
  /// legacy rule G(j) >= CT and (ISC(j) <= 0 or G(j) >= CTL), using the current CT and CTL.
  std::span<const int> wanted_constraint_gradients() const;
  /// At a finite-difference request: which variable (0-based, CNMN01's III-1) is perturbed.
  int finite_difference_index() const;
  /// At the first finite-difference request of a gradient (finite_difference_index() == 0):
  /// the NDV points (unscaled) CNMN01 will ask for, in order. They are known in advance because
  /// CNMN01 perturbs one variable at a time from the same base point and restores it after each
  /// request. Empty when not at such a request.
  std::vector<std::vector<double>> finite_difference_points() const;

  /// Answer an evaluate request. g must have NCON entries. Non-finite values are accepted and
  /// passed to the algorithm (legacy behaviour); the callback API stops on them instead.
  void set_values(double obj, std::span<const double> g);
  /// Answer a gradient request. df has NDV entries. For NFDG = 1, `constraint_gradients` holds
  /// the gradients of wanted_constraint_gradients() in that order, gradient k in
  /// [k*NDV, (k+1)*NDV); for NFDG = 2 it must be empty.
  void set_gradient(std::span<const double> df, std::span<const double> constraint_gradients = {});

  // --- answering in place ---------------------------------------------------------------------
  // The legacy caller computes G, DF and the constraint gradients straight into CONMIN's own
  // arrays. These give the caller the solver's storage for the pending request, so that
  // answering copies nothing; the run is bit for bit the one set_values / set_gradient give with
  // the same numbers. Each throws std::invalid_argument when its request is not pending.
  //
  //   if (r == conmin::Request::evaluate) {
  //     s.set_values_in_place(f(s.x(), s.values_target()));
  //   } else {
  //     df(s.x(), s.gradient_target());
  //     for (k = 0; k < wanted.size(); ++k) dg(wanted[k], s.x(), s.constraint_gradient_target(k));
  //     s.set_gradient_in_place();
  //   }
  /// Evaluate request: G(1..NCON), NCON entries to overwrite.
  std::span<double> values_target();
  /// Evaluate request: OBJ, with G as the caller left it in values_target().
  void set_values_in_place(double obj);
  /// Gradient request: DF, NDV entries to overwrite.
  std::span<double> gradient_target();
  /// NFDG = 1 gradient request: the gradient of wanted_constraint_gradients()[k], NDV entries
  /// (a column of the legacy matrix A).
  std::span<double> constraint_gradient_target(std::size_t k);
  /// Gradient request: DF and (NFDG = 1) the wanted gradients as left in the targets.
  void set_gradient_in_place();

  /// Stops the run at the current point (the reverse-communication way to give up). The final
  /// design is the last accepted iterate (see last_good_x()).
  void abort(TerminationReason reason = TerminationReason::analysis_failed);

  // --- observing (read-only; never changes an iterate) ---------------------------------------
  /// Called at each SolverEvent of each iteration with a snapshot of the state (see
  /// IterationState). Pass an empty function to stop observing.
  void set_observer(std::function<void(const IterationState&)> observer);
  /// The snapshot an observer would get now (event fields as of the last event).
  IterationState iteration_state(SolverEvent event) const;

  // --- state ----------------------------------------------------------------------------------
  bool finished() const;
  ResumePoint resume_point() const;  ///< IGOTO
  TerminationReason reason() const;
  /// The legacy "TERMINATION CRITERION" lines that hold at the end (as the final print lists).
  std::vector<std::string> termination_messages() const;
  double obj() const;                 ///< OBJ held by the solver
  std::span<const double> g() const;  ///< G(1..NCON) held by the solver
  int iteration() const;              ///< ITER
  int objective_calls() const;        ///< NCAL(1): function evaluations incl. finite differences
  int gradient_calls() const;         ///< NCAL(2): gradient stages
  const std::vector<IterationRecord>& history() const;
  /// The last accepted iterate (start point, or the point after the last completed iteration),
  /// with its OBJ and G: the "last good design" after an abort.
  const IterationRecord& last_good() const;
  /// Final active (CT <= G_j <= CTAM, CTL/CTBM when linear) and violated (G_j > CTAM) constraints
  /// and active side constraints (-(i+1) lower bound of x_i, +(i+1) upper bound), as the legacy
  /// final print determines them. Valid when finished().
  std::vector<int> active_constraints() const;
  std::vector<int> violated_constraints() const;
  std::vector<int> active_side_constraints() const;
  /// The options after the legacy defaults (CT negative, zeros replaced, DABFUN after the first
  /// evaluation, N1..N5 derived), and every substitution made. The run notes substitutions
  /// without allocating and substitutions() builds their records on its first call after a new
  /// one: unlike the other readers, it must not be called from two threads at once on one solver.
  const Options& effective_options() const;
  const std::vector<Substitution>& substitutions() const;

 private:
  friend struct detail::SolverAccess;
  std::unique_ptr<detail::State> state_;
};

}  // namespace conmin
