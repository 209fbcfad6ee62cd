/* conmin_c.h: the C interface of the CONMIN port (C99 and C++).
 *
 * Two forms over the same solver:
 *   - reverse communication, the shape of the legacy CONMIN call loop (the tests cut this
 *     example out of the header and compile it as C99, with tests/c_api/header_example.c giving
 *     the analysis(), gradient() and arrays g, df, dg it leaves to the reader):
 */
/* BEGIN EXAMPLE
int solve(int ndv, int ncon, const double* x0) {
  conmin_solver* s = conmin_create(ndv, ncon);
  conmin_status r;
  if (s == NULL) return 1;
  conmin_set_start(s, x0);
  conmin_set_option(s, "ITMAX", 40);
  for (r = conmin_next(s); r == CONMIN_EVALUATE || r == CONMIN_GRADIENT; r = conmin_next(s)) {
    const double* x = conmin_x(s);
    if (r == CONMIN_EVALUATE) {
      conmin_set_values(s, analysis(x, g), g);
    } else {
      gradient(x, df, dg, conmin_wanted(s), conmin_wanted_count(s));
      conmin_set_gradient(s, df, dg);
    }
  }
  if (r == CONMIN_ERROR) puts(conmin_error(s));
  else printf("%s after %d iterations\n", conmin_reason_text(s), conmin_iterations(s));
  conmin_destroy(s);
  return r == CONMIN_ERROR;
}
   END EXAMPLE */
/*   - callbacks: conmin_minimize(s, values, gradient, user) runs the whole loop.
 *
 * Indices are 0-based (constraint j is g[j]); the legacy printed report and result.json number
 * constraints from 1. Every function returning conmin_status returns CONMIN_ERROR (-1) on bad
 * input or a call out of protocol, and conmin_error() names the C function, the argument or
 * option and the allowed range; a conmin_status call (or conmin_get_option) that succeeds
 * clears conmin_error(). */
#ifndef CONMIN_CONMIN_C_H
#define CONMIN_CONMIN_C_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct conmin_solver conmin_solver;

/* What conmin_next() wants (the legacy INFO with IGOTO != 0; 0 is IGOTO = 0), and what the
 * set-up functions return (CONMIN_OK or CONMIN_ERROR). The values are those of the int codes of
 * earlier versions, so int variables holding them go on working. */
typedef enum conmin_status {
  CONMIN_ERROR = -1,   /* bad input or protocol error: see conmin_error() */
  CONMIN_OK = 0,       /* a set-up call succeeded */
  CONMIN_FINISHED = 0, /* conmin_x/obj/g hold the final design */
  CONMIN_EVALUATE = 1, /* INFO = 1: objective and constraints at conmin_x() */
  CONMIN_GRADIENT = 2  /* INFO = 2: gradients at conmin_x() */
} conmin_status;

/* Why the run stopped (conmin::TerminationReason, same order). */
typedef enum conmin_termination {
  CONMIN_RUNNING = 0,
  CONMIN_ITERATION_LIMIT,      /* ITER = ITMAX */
  CONMIN_RELATIVE_CHANGE,      /* DELFUN test held ITRM times */
  CONMIN_ABSOLUTE_CHANGE,      /* DABFUN test held ITRM times */
  CONMIN_INFEASIBLE_LIMIT,     /* NFEASCT iterations without a feasible design */
  CONMIN_ACTIVE_SET_OVERFLOW,  /* NAC >= N3 */
  CONMIN_UNBOUNDED_OBJECTIVE,  /* OBJ <= -1e40 */
  CONMIN_LINEAR_UNCONSTRAINED, /* LINOBJ with no constraints or bounds */
  CONMIN_ANALYSIS_FAILED,      /* non-finite value, or a callback returned non-zero */
  CONMIN_ABORTED
} conmin_termination;

/* The version of the library, "MAJOR.MINOR.PATCH" (the CMake package version). */
const char* conmin_version(void);

/* A new problem with NDV >= 1 variables and NCON >= 0 constraints g_j(x) <= 0; the start point
 * is 0 until conmin_set_start(). NULL when out of memory or the sizes are out of range. */
conmin_solver* conmin_create(int ndv, int ncon);
void conmin_destroy(conmin_solver* s);
int conmin_ndv(const conmin_solver* s);  /* NDV as created (0 for NULL) */
int conmin_ncon(const conmin_solver* s); /* NCON as created (0 for NULL) */

/* Set-up, before the first conmin_next() or conmin_minimize(). */
conmin_status conmin_set_start(conmin_solver* s, const double* x0);                 /* NDV values */
conmin_status conmin_set_bounds(conmin_solver* s, const double* vlb, const double* vub); /* NSIDE=1 */
conmin_status conmin_set_linear(conmin_solver* s, const int* isc); /* ISC: NCON flags, > 0 = linear */
conmin_status conmin_set_scaling(conmin_solver* s, const double* scal); /* SCAL, used when NSCAL < 0 */
/* A control by its legacy name (ITMAX, DELFUN, NFDG, IPRINT, CT, ..., case-insensitive), or
 * CONSTANTS (0 = legacy single-precision literals, 1 = double). The value is checked here
 * (IPRINT 0..5, NFDG 0..2, an integer for an integer control, finite); N1..N5 against NDV and
 * NCON when the run starts. */
conmin_status conmin_set_option(conmin_solver* s, const char* name, double value);
/* Its value (the effective one once running); NaN and conmin_error() set for an unknown name. */
double conmin_get_option(const conmin_solver* s, const char* name);
/* The legacy printed report (IPRINT 1..5), one line at a time without the newline. */
typedef void (*conmin_report_fn)(const char* line, void* user);
conmin_status conmin_set_report(conmin_solver* s, conmin_report_fn report, void* user);

/* ---- reverse communication ---- */
conmin_status conmin_next(conmin_solver* s); /* CONMIN_EVALUATE, _GRADIENT, _FINISHED or _ERROR */
const double* conmin_x(const conmin_solver* s); /* NDV values, unscaled */
int conmin_finite_difference_point(const conmin_solver* s); /* INFOG: 1 at an FD evaluation */
/* NFDG = 1 gradient request: the constraints whose gradients are wanted (0-based). */
int conmin_wanted_count(const conmin_solver* s);
const int* conmin_wanted(const conmin_solver* s);
conmin_status conmin_set_values(conmin_solver* s, double obj, const double* g); /* g: NCON values */
/* df: NDV values; dg (NFDG = 1): the gradient of wanted constraint k at dg[k*NDV .. k*NDV+NDV),
 * NULL when none is wanted or NFDG = 2. */
conmin_status conmin_set_gradient(conmin_solver* s, const double* df, const double* dg);

/* ---- callbacks ---- */
/* Set *obj and g[0..NCON); return 0, or non-zero when the analysis failed. */
typedef int (*conmin_values_fn)(const double* x, double* obj, double* g, void* user);
/* Set df[0..NDV); for NFDG = 1 also the rows j in wanted[0..nwanted) of the NCON x NDV row-major
 * Jacobian dg (dg[j*NDV + i] = d g_j / d x_i). Return 0, or non-zero on failure. */
typedef int (*conmin_gradient_fn)(const double* x, double* df, double* dg, const int* wanted,
                                  int nwanted, void* user);
/* Runs CONMIN to the end; gradient may be NULL when NFDG = 0. A failing callback ends the run
 * with CONMIN_ANALYSIS_FAILED and the last good design. Returns CONMIN_FINISHED or ERROR. */
conmin_status conmin_minimize(conmin_solver* s, conmin_values_fn values, conmin_gradient_fn gradient,
                    void* user);

/* ---- results (valid after CONMIN_FINISHED; during a run: the current values) ---- */
double conmin_obj(const conmin_solver* s);
const double* conmin_g(const conmin_solver* s); /* NCON values */
int conmin_iterations(const conmin_solver* s);       /* ITER */
int conmin_objective_calls(const conmin_solver* s);  /* NCAL(1), incl. finite differences */
int conmin_gradient_calls(const conmin_solver* s);   /* NCAL(2) */
conmin_termination conmin_reason(const conmin_solver* s); /* CONMIN_ITERATION_LIMIT, ... */
const char* conmin_reason_text(const conmin_solver* s);
const char* conmin_error(const conmin_solver* s); /* the last error message, "" if none */

/* ---- the verdict (after CONMIN_FINISHED): one rule for success ----
 * CONMIN's own stop never says that the design is an optimum. conmin_check() makes the
 * first-order (KKT) check of the final design with these functions (gradient NULL: central
 * differences; otherwise the gradients the run's NFDG supplies), outside CONMIN's call sequence
 * (1 + 2 NDV calls of values); the feasibility tolerance is the run's CTMIN (CTLMIN for linear
 * constraints), the thickness inside which CONMIN itself counts a constraint as satisfied. */
conmin_status conmin_check(conmin_solver* s, conmin_values_fn values, conmin_gradient_fn gradient, void* user);
/* 1 only when conmin_check() found a KKT point within tolerance (conmin::Summary::success). */
int conmin_success(const conmin_solver* s);
/* The stop in plain words, the words of `propopt conmin` and Python: "converged: ..., at a KKT
 * point" only after a successful check, "stopped because ..." otherwise ("" while running). */
const char* conmin_stop_text(const conmin_solver* s);
/* "KKT point within tolerance", "stopped, not an optimum: ...", "infeasible by ...", or
 * "not checked (conmin_check)". */
const char* conmin_verdict_text(const conmin_solver* s);

#ifdef __cplusplus
}
#endif

#endif /* CONMIN_CONMIN_C_H */
