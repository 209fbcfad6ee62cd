/* The C interface on manual Example 2 (Rosen-Suzuki, analytic gradients, NFDG = 1; reference/
 * conmin-legacy/manual_ex2_rosen_suzuki_analytic), written in C99:
 *  1. the reverse-communication loop at IPRINT = 5 with the report callback; every request is
 *     printed as a "CALL,<calls.csv row>" record between the report lines, so that the test
 *     compares both with the legacy printout and calls.csv (compare_legacy_run.py);
 *  2. the callback form conmin_minimize() on the same problem must end at the same design, bit
 *     for bit, after the same number of iterations and calls;
 *  3. conmin_check() / conmin_success(): the verdict of both forms, the same words;
 *  4. bad input is refused with a message naming the C function and its argument or option,
 *     when it is given (IPRINT = 9 at conmin_set_option); a call that succeeds clears the error;
 *     conmin_version() is MAJOR.MINOR.PATCH. */
#include <conmin/conmin_c.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void rosen_suzuki(const double* x, double* f, double* g) {
  const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
  *f = x1 * x1 - 5 * x1 + x2 * x2 - 5 * x2 + 2 * x3 * x3 - 21 * x3 + x4 * x4 + 7 * x4 + 50;
  g[0] = x1 * x1 + x1 + x2 * x2 - x2 + x3 * x3 + x3 + x4 * x4 - x4 - 8;
  g[1] = x1 * x1 - x1 + 2 * x2 * x2 + x3 * x3 + 2 * x4 * x4 - x4 - 10;
  g[2] = 2 * x1 * x1 + 2 * x1 + x2 * x2 - x2 + x3 * x3 - x4 - 5;
}

/* df and the 3 x 4 row-major Jacobian of g. */
static void rosen_suzuki_gradient(const double* x, double* df, double* jac) {
  const double j[12] = {2 * x[0] + 1, 2 * x[1] - 1, 2 * x[2] + 1, 2 * x[3] - 1,
                        2 * x[0] - 1, 4 * x[1],     2 * x[2],     4 * x[3] - 1,
                        4 * x[0] + 2, 2 * x[1] - 1, 2 * x[2],     -1.};
  df[0] = 2 * x[0] - 5;
  df[1] = 2 * x[1] - 5;
  df[2] = 4 * x[2] - 21;
  df[3] = 2 * x[3] + 7;
  memcpy(jac, j, sizeof j);
}

/* Fortran ES25.17E3, the number format of calls.csv. */
static void print_es(double v) {
  char buf[64];
  int e = 0;
  snprintf(buf, sizeof buf, "%.17E", v);
  e = atoi(strchr(buf, 'E') + 1);
  *strchr(buf, 'E') = '\0';
  printf(",%s%sE%c%03d", v < 0 ? "" : " ", buf, e < 0 ? '-' : '+', abs(e));
}

static void print_line(const char* line, void* user) {
  (void)user;
  printf("%s\n", line);
}

static conmin_solver* example2(int iprint) {
  static const double x0[4] = {1, 1, 1, 1};
  conmin_solver* s = conmin_create(4, 3);
  if (!s || conmin_set_start(s, x0) || conmin_set_option(s, "NFDG", 1) ||
      conmin_set_option(s, "ITMAX", 40) || conmin_set_option(s, "IPRINT", iprint) ||
      /* the legacy driver's dimensions, printed in the IPRINT >= 2 heading */
      conmin_set_option(s, "N1", 6) || conmin_set_option(s, "N2", 11) ||
      conmin_set_option(s, "N3", 11) || conmin_set_option(s, "N4", 11) ||
      conmin_set_option(s, "N5", 22)) {
    fprintf(stderr, "set-up failed\n");
    exit(2);
  }
  return s;
}

static int values(const double* x, double* f, double* g, void* user) {
  (void)user;
  rosen_suzuki(x, f, g);
  return 0;
}

static int gradient(const double* x, double* df, double* dg, const int* wanted, int n, void* user) {
  (void)wanted;
  (void)n;
  (void)user;
  rosen_suzuki_gradient(x, df, dg); /* every row: only the wanted ones are read */
  return 0;
}

static int failing_values(const double* x, double* f, double* g, void* user) {
  int* calls = (int*)user;
  rosen_suzuki(x, f, g);
  return ++*calls > 5; /* the analysis "fails" at the 6th evaluation */
}

int main(void) {
  int failures = 0, r = 0, call = 0;
  double df[4], jac[12], packed[12], f = 0, g[3];
  conmin_solver* rc = example2(5);
  conmin_solver* cb = example2(0);
  conmin_set_report(rc, print_line, NULL);
  for (r = conmin_next(rc); r > 0; r = conmin_next(rc)) {
    const double* x = conmin_x(rc);
    int i, k;
    if (r == CONMIN_EVALUATE) {
      rosen_suzuki(x, &f, g);
      if (conmin_set_values(rc, f, g)) break;
    } else {
      const int* wanted = conmin_wanted(rc);
      rosen_suzuki_gradient(x, df, jac);
      for (k = 0; k < conmin_wanted_count(rc); ++k)
        for (i = 0; i < 4; ++i) packed[k * 4 + i] = jac[wanted[k] * 4 + i];
      if (conmin_set_gradient(rc, df, packed)) break;
      f = conmin_obj(rc);
      memcpy(g, conmin_g(rc), sizeof g);
    }
    printf("CALL,%d,%s", ++call, r == CONMIN_EVALUATE ? "obj" : "grad");
    for (i = 0; i < 4; ++i) print_es(x[i]);
    print_es(f);
    for (i = 0; i < 3; ++i) print_es(g[i]);
    printf(",%d,%d\n", conmin_finite_difference_point(rc), conmin_iterations(rc));
  }
  if (r != CONMIN_FINISHED) {
    fprintf(stderr, "reverse communication: %s\n", conmin_error(rc));
    return 2;
  }
  if (conmin_minimize(cb, values, gradient, NULL) != CONMIN_FINISHED) {
    fprintf(stderr, "callbacks: %s\n", conmin_error(cb));
    return 2;
  }
  if (conmin_obj(cb) != conmin_obj(rc) || memcmp(conmin_x(cb), conmin_x(rc), 4 * sizeof(double)) ||
      conmin_iterations(cb) != conmin_iterations(rc) ||
      conmin_objective_calls(cb) != conmin_objective_calls(rc) ||
      conmin_reason(cb) != conmin_reason(rc)) {
    fprintf(stderr, "callback form ended elsewhere: OBJ %.17g vs %.17g\n", conmin_obj(cb),
            conmin_obj(rc));
    ++failures;
  }
  /* One rule for success: nothing is claimed before conmin_check(); after it, both forms give the
   * same verdict and stop in propopt conmin's words, and the manual's answer (g3 inside CTMIN =
   * 0.004) is not "infeasible". */
  if (conmin_success(cb) != 0 || strcmp(conmin_verdict_text(cb), "not checked (conmin_check)") != 0) {
    fprintf(stderr, "an unchecked run claims success: %s\n", conmin_verdict_text(cb));
    ++failures;
  }
  if (conmin_check(rc, values, gradient, NULL) != 0 || conmin_check(cb, values, gradient, NULL) != 0) {
    fprintf(stderr, "conmin_check: %s %s\n", conmin_error(rc), conmin_error(cb));
    ++failures;
  }
  if (strcmp(conmin_verdict_text(rc), conmin_verdict_text(cb)) != 0 ||
      strcmp(conmin_stop_text(rc), conmin_stop_text(cb)) != 0 || strstr(conmin_verdict_text(cb), "infeasible") ||
      conmin_success(cb) != (strncmp(conmin_verdict_text(cb), "KKT point within tolerance", 26) == 0)) {
    fprintf(stderr, "verdict: %s / %s; stop: %s\n", conmin_verdict_text(rc), conmin_verdict_text(cb),
            conmin_stop_text(cb));
    ++failures;
  }
  conmin_destroy(rc);
  conmin_destroy(cb);

  /* A failing analysis ends the run with the last good design. */
  {
    int calls = 0;
    conmin_solver* s = example2(0);
    if (conmin_minimize(s, failing_values, gradient, &calls) != CONMIN_FINISHED ||
        conmin_reason(s) != CONMIN_ANALYSIS_FAILED || !isfinite(conmin_obj(s))) {
      fprintf(stderr, "a failing callback must end with CONMIN_ANALYSIS_FAILED\n");
      ++failures;
    }
    conmin_destroy(s);
  }
  /* Bad input: the message names the field. */
  {
    conmin_solver* s = example2(0);
    if (conmin_set_option(s, "ITMAXX", 3) != CONMIN_ERROR || !strstr(conmin_error(s), "ITMAXX")) {
      fprintf(stderr, "an unknown option must be refused by name: %s\n", conmin_error(s));
      ++failures;
    }
    if (conmin_set_option(s, "IPRINT", 9) != CONMIN_ERROR ||
        !strstr(conmin_error(s), "conmin_set_option: IPRINT must be in 0..5, got 9")) {
      fprintf(stderr, "IPRINT = 9 must be refused when set: %s\n", conmin_error(s));
      ++failures;
    }
    if (conmin_get_option(s, "IPRINT") != 0) {
      fprintf(stderr, "a refused value must leave the option as it was\n");
      ++failures;
    }
    /* A call that succeeds clears the last error. */
    if (conmin_set_option(s, "ITMAX", 20) != CONMIN_OK || conmin_error(s)[0] != '\0') {
      fprintf(stderr, "a successful call must clear conmin_error(): %s\n", conmin_error(s));
      ++failures;
    }
    if (!isnan(conmin_get_option(s, "ITMAXX")) ||
        !strstr(conmin_error(s), "conmin_get_option: unknown CONMIN option \"ITMAXX\"")) {
      fprintf(stderr, "an unknown option must be an error of conmin_get_option: %s\n", conmin_error(s));
      ++failures;
    }
    if (conmin_get_option(s, "ITMAX") != 20 || conmin_error(s)[0] != '\0') {
      fprintf(stderr, "conmin_get_option must read ITMAX and clear the error: %s\n", conmin_error(s));
      ++failures;
    }
    /* Messages speak C: the function and its argument, never the C++ classes. */
    if (conmin_set_values(s, 1.0, NULL) != CONMIN_ERROR ||
        strcmp(conmin_error(s), "conmin_set_values: call conmin_next() first") != 0) {
      fprintf(stderr, "conmin_set_values before conmin_next: %s\n", conmin_error(s));
      ++failures;
    }
    if (conmin_next(s) != CONMIN_EVALUATE || conmin_next(s) != CONMIN_ERROR ||
        strcmp(conmin_error(s), "conmin_next: the pending request was not answered") != 0) {
      fprintf(stderr, "an unanswered request: %s\n", conmin_error(s));
      ++failures;
    }
    if (conmin_set_gradient(s, NULL, NULL) != CONMIN_ERROR ||
        strstr(conmin_error(s), "conmin::") != NULL || !strstr(conmin_error(s), "conmin_set_gradient: df ")) {
      fprintf(stderr, "conmin_set_gradient(NULL): %s\n", conmin_error(s));
      ++failures;
    }
    conmin_destroy(s);
    s = example2(0);
    if (conmin_minimize(s, values, NULL, NULL) != CONMIN_ERROR ||
        strcmp(conmin_error(s), "conmin_minimize: gradient (the gradient callback) must not be NULL "
                                "when NFDG = 1") != 0) {
      fprintf(stderr, "conmin_minimize without its gradient callback: %s\n", conmin_error(s));
      ++failures;
    }
    conmin_destroy(s);
    {
      int major = -1, minor = -1, patch = -1, end = 0;
      if (sscanf(conmin_version(), "%d.%d.%d%n", &major, &minor, &patch, &end) != 3 ||
          conmin_version()[end] != '\0' || major < 0) {
        fprintf(stderr, "conmin_version must be MAJOR.MINOR.PATCH: %s\n", conmin_version());
        ++failures;
      }
    }
    if (conmin_create(0, 1) != NULL) {
      fprintf(stderr, "NDV = 0 must be refused\n");
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}
