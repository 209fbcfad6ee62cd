// The verdict beside CONMIN's own stop: a first-order (Karush-Kuhn-Tucker) check of the final
// point. CONMIN stops when the objective stops changing (DELFUN/DABFUN for ITRM iterations), at
// ITMAX, or after too many infeasible iterations; none of these says the point is an optimum, and
// a constraint inside the thickness CTMIN counts as "satisfied" although g_j > 0. This check is
// run after the solver, on values and gradients at the final point only: it never changes an
// iterate and never enters CONMIN's call sequence.
//
// For  min f(x)  s.t.  g_j(x) <= 0 (j = 1..m),  l <= x <= u,  a KKT point satisfies
//   stationarity     grad f + sum_j lambda_j grad g_j + sum_i (mu_i^u - mu_i^l) e_i = 0,
//   dual feasibility lambda, mu >= 0,
//   primal feasibility g_j <= 0, l <= x <= u,
//   complementarity  lambda_j g_j = 0, mu_i^l (l_i - x_i) = 0, mu_i^u (x_i - u_i) = 0.
// The multipliers of the near-active constraints and bounds are the non-negative least-squares
// solution (Lawson & Hanson 1974, "Solving Least Squares Problems", ch. 23, algorithm NNLS) of
//   min || J lambda + grad f ||_2  s.t. lambda >= 0,  J = [grad g_j ..., +e_i (upper), -e_i (lower)],
// and the stationarity residual is what that best choice leaves.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

namespace conmin {

struct Options;
struct Problem;
struct Summary;

/// Non-negative least squares, min ||A z - b||_2 subject to z >= 0 (Lawson-Hanson active set).
/// A is column-major with `rows` rows (A[col * rows + row]); returns z (A.size()/rows entries).
std::vector<double> nonnegative_least_squares(std::span<const double> a, std::size_t rows,
                                              std::span<const double> b);

/// When the check calls the point a KKT point (documented in docs/cli.md, "propopt conmin", and docs/conmin-method.md).
struct VerdictTolerances {
  /// A constraint enters the multiplier estimate when g_j >= -active (CONMIN's own default
  /// thickness |CT| = 0.1: the constraints CONMIN itself would treat as active).
  double active = 0.1;
  /// A bound enters it when x is within active_bound*max(1,|bound|) of it (CONMIN itself puts a
  /// variable exactly on a bound and treats it as active within 1e-6 of that normalised distance).
  double active_bound = 1.0e-3;
  /// Largest allowed g_j of a non-linear constraint: the run's own CTMIN (tolerances_of_run), the
  /// thickness inside which CONMIN itself counts the constraint as satisfied (absolute: CONMIN
  /// constraints are meant to be normalised, g = sigma/sigma_allow - 1; default CONMIN's 0.004).
  double feasibility = 0.004;
  /// The same for a linear constraint (PointDerivatives::linear): the run's CTLMIN (default 0.001).
  double feasibility_linear = 0.001;
  /// Largest allowed bound violation max(l_i - x_i, x_i - u_i) (CONMIN puts x on a bound exactly).
  double bound_feasibility = 1.0e-3;
  /// max_i |residual_i| s_i / max(1, max_i |df_i| s_i) with s_i = max(1, |x_i|): the residual per
  /// relative change of each variable, against the objective's own such sensitivity.
  double stationarity = 1.0e-2;
  /// max_j |lambda_j * slack_j| / max(1, |f|).
  double complementarity = 1.0e-2;
  /// Supplied and central-difference gradients agree when |a - c| <= gradient * max(1, |c|).
  double gradient = 1.0e-4;
};

/// Values and first derivatives at the point checked.
struct PointDerivatives {
  std::vector<double> x;
  double f = 0;
  std::vector<double> g;                 ///< NCON values
  std::vector<double> df;                ///< NDV entries
  std::vector<std::vector<double>> dg;   ///< NCON rows of NDV entries
  std::vector<double> lower, upper;      ///< bounds, or both empty
  std::vector<bool> linear;              ///< ISC > 0 per constraint, or empty (all non-linear)
};

/// One multiplier of the estimate.
struct Multiplier {
  enum class Kind { constraint, lower_bound, upper_bound } kind = Kind::constraint;
  int index = 0;        ///< 0-based constraint or variable
  double value = 0;     ///< lambda or mu (>= 0)
  double slack = 0;     ///< g_j, or l_i - x_i, or x_i - u_i (<= 0 when satisfied)
};

/// The numbers of the first-order check.
struct KktCheck {
  std::vector<Multiplier> multipliers;   ///< one per near-active constraint or bound
  std::vector<double> residual;          ///< grad f + J lambda (NDV entries)
  double stationarity = 0;               ///< ||residual||_inf
  double stationarity_relative = 0;      ///< scaled by max(1,|x_i|), see VerdictTolerances
  double gradient_norm = 0;              ///< ||grad f||_inf
  double max_violation = 0;              ///< largest violation (0 when feasible)
  std::string worst_violated;            ///< "g2", "x1 >= 0" ... ("" when feasible)
  /// Constraints with 0 < g_j <= their tolerance (CTMIN/CTLMIN): feasible for CONMIN, strictly
  /// violated (0-based, worst first).
  std::vector<int> tolerated;
  double complementarity = 0;            ///< max |multiplier * slack|
  double complementarity_relative = 0;   ///< complementarity / max(1, |f|)
};

/// The plain answer.
enum class VerdictKind { kkt_point, not_optimal, infeasible, not_checked };

struct Verdict {
  VerdictKind kind = VerdictKind::not_checked;
  /// "KKT point within tolerance", "stopped, not an optimum: ...", "infeasible by ...".
  std::string text;
  KktCheck kkt;
};

/// The first-order check of one point (names: variable and constraint names for messages, may be
/// empty: x1.., g1..; a constraint name is said as "g2 (stress in bar 2)").
Verdict first_order_verdict(const PointDerivatives& point, const VerdictTolerances& tol = {},
                            const std::vector<std::string>& variable_names = {},
                            const std::vector<std::string>& constraint_names = {});

/// The tolerances of a run: feasibility = |CTMIN| and feasibility_linear = |CTLMIN| of its
/// effective options (the values CONMIN used), the rest the defaults.
VerdictTolerances tolerances_of_run(const Options& effective);

/// "g2" or, with a name, "g2 (stress in bar 2)" (index 0-based).
std::string constraint_label(int index, const std::vector<std::string>& constraint_names = {});

/// The stop in plain words, the same in the library, the C API, `propopt conmin` and Python:
/// "converged: <why>, at a KKT point" only when CONMIN stopped on its objective-change test and
/// the verdict is a KKT point; "stopped because <why>" otherwise.
std::string stop_sentence(const Summary& summary, VerdictKind kind);

/// The first-order check of a finished run's final point (summary.x) with the problem's own
/// functions: summary.verdict. Gradients: problem.gradient where the run's NFDG supplies them
/// (all constraint rows asked for), central differences otherwise. Made after the run, outside
/// CONMIN's call sequence (1 + 2 NDV calls of problem.values, not in summary.calls); a NaN or
/// Inf near the point leaves the verdict not_checked with the reason in its text.
void check_final_point(const Problem& problem, Summary& summary);

/// f and g at x (g has NCON entries); may return NaN/Inf, which the caller reports.
using PointFunction = std::function<void(std::span<const double> x, double& f, std::span<double> g)>;

/// Central differences (f(x+h e_i) - f(x-h e_i)) / 2h of f and every g_j, h_i = 6.06e-6 *
/// max(1, |x_i|) (cube root of the double epsilon: the step that balances truncation, O(h^2),
/// and round-off, O(eps/h)). 2*NDV calls of `values`. Throws std::runtime_error naming the
/// variable when a value is not finite.
void central_difference_gradients(const PointFunction& values, std::span<const double> x, int ncon,
                                  std::vector<double>& df, std::vector<std::vector<double>>& dg);

/// The largest disagreements between supplied and central-difference gradients.
struct GradientMismatch {
  int function = -1;        ///< -1 objective, j >= 0 constraint j
  int variable = 0;         ///< 0-based
  double supplied = 0, central = 0;
  double error = 0;         ///< |supplied - central| / max(1, |central|)
};
/// Entries whose error exceeds `tolerance`, worst first (at most `limit`). Functions whose
/// supplied gradient is empty are skipped.
std::vector<GradientMismatch> compare_gradients(std::span<const double> df_supplied,
                                                const std::vector<std::vector<double>>& dg_supplied,
                                                std::span<const double> df_central,
                                                const std::vector<std::vector<double>>& dg_central,
                                                double tolerance, std::size_t limit = 5);

}  // namespace conmin
