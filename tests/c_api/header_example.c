/* The example of conmin_c.h's header comment as a C99 program: the example (header_example_body.c,
 * cut out of the header by tests/c_api/CMakeLists.txt) leaves the analysis to the reader; here
 * it is manual Example 2 (Rosen-Suzuki, reference/conmin-legacy/manual_ex2_rosen_suzuki_analytic),
 * started at x = (1, 1, 1, 1). */
#include <conmin/conmin_c.h>
#include <stdio.h>

static double g[3], df[4], dg[3 * 4];

/* The objective; the three constraints in g. */
static double analysis(const double* x, double* gx) {
  const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
  gx[0] = x1 * x1 + x1 + x2 * x2 - x2 + x3 * x3 + x3 + x4 * x4 - x4 - 8;
  gx[1] = x1 * x1 - x1 + 2 * x2 * x2 + x3 * x3 + 2 * x4 * x4 - x4 - 10;
  gx[2] = 2 * x1 * x1 + 2 * x1 + x2 * x2 - x2 + x3 * x3 - x4 - 5;
  return x1 * x1 - 5 * x1 + x2 * x2 - 5 * x2 + 2 * x3 * x3 - 21 * x3 + x4 * x4 + 7 * x4 + 50;
}

/* df, and row k of dg for each wanted constraint (NFDG = 1; unused at the default NFDG = 0). */
static void gradient(const double* x, double* grad, double* rows, const int* wanted, int nwanted) {
  int k;
  grad[0] = 2 * x[0] - 5;
  grad[1] = 2 * x[1] - 5;
  grad[2] = 4 * x[2] - 21;
  grad[3] = 2 * x[3] + 7;
  for (k = 0; k < nwanted; ++k) {
    const double j[3][4] = {{2 * x[0] + 1, 2 * x[1] - 1, 2 * x[2] + 1, 2 * x[3] - 1},
                            {2 * x[0] - 1, 4 * x[1], 2 * x[2], 4 * x[3] - 1},
                            {4 * x[0] + 2, 2 * x[1] - 1, 2 * x[2], -1.}};
    int i;
    for (i = 0; i < 4; ++i) rows[k * 4 + i] = j[wanted[k]][i];
  }
}

#include "header_example_body.c"

int main(void) {
  const double x0[4] = {1, 1, 1, 1};
  return solve(4, 3, x0);
}
