// The first-order (KKT) check of a final point: multipliers by Lawson-Hanson NNLS, stationarity,
// feasibility, complementarity, and a plain verdict (see conmin/verdict.hpp).
#include <algorithm>
#include <cmath>
#include <conmin/verdict.hpp>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace conmin {

namespace {

/// Least squares min ||A_P z - b|| over the columns `cols` of A by Householder QR (Golub & Van
/// Loan, alg. 5.3.2); a column whose remaining norm is negligible gets z = 0 (rank deficiency).
std::vector<double> least_squares_on(std::span<const double> a, std::size_t rows,
                                     std::span<const double> b, const std::vector<std::size_t>& cols) {
  const std::size_t k = cols.size();
  std::vector<double> q(rows * k), rhs(b.begin(), b.end());
  for (std::size_t c = 0; c < k; ++c)
    for (std::size_t r = 0; r < rows; ++r) q[c * rows + r] = a[cols[c] * rows + r];
  double scale = 0;
  for (double v : q) scale = std::max(scale, std::abs(v));
  const double negligible = 1.0e-12 * std::max(scale, 1.0e-300);
  std::vector<bool> usable(k, false);
  std::size_t pivot_row = 0;
  std::vector<std::size_t> pivot_of(k, rows);
  for (std::size_t c = 0; c < k && pivot_row < rows; ++c) {
    double norm2 = 0;
    for (std::size_t r = pivot_row; r < rows; ++r) norm2 += q[c * rows + r] * q[c * rows + r];
    const double norm = std::sqrt(norm2);
    if (norm <= negligible) continue;
    usable[c] = true;
    pivot_of[c] = pivot_row;
    // Householder vector v = x - alpha e1, alpha = -sign(x1)|x|.
    const double x1 = q[c * rows + pivot_row];
    const double alpha = x1 > 0 ? -norm : norm;
    std::vector<double> v(rows, 0.0);
    for (std::size_t r = pivot_row; r < rows; ++r) v[r] = q[c * rows + r];
    v[pivot_row] -= alpha;
    double vv = 0;
    for (std::size_t r = pivot_row; r < rows; ++r) vv += v[r] * v[r];
    if (vv > 0) {
      auto reflect = [&](double* col) {
        double d = 0;
        for (std::size_t r = pivot_row; r < rows; ++r) d += v[r] * col[r];
        const double f = 2.0 * d / vv;
        for (std::size_t r = pivot_row; r < rows; ++r) col[r] -= f * v[r];
      };
      for (std::size_t cc = c; cc < k; ++cc) reflect(&q[cc * rows]);
      reflect(rhs.data());
    }
    ++pivot_row;
  }
  // Back substitution on the usable columns (upper triangular in their pivot rows).
  std::vector<double> z(k, 0.0);
  for (std::size_t c = k; c-- > 0;) {
    if (!usable[c]) continue;
    const std::size_t r = pivot_of[c];
    double s = rhs[r];
    for (std::size_t cc = c + 1; cc < k; ++cc)
      if (usable[cc]) s -= q[cc * rows + r] * z[cc];
    z[c] = s / q[c * rows + r];
  }
  return z;
}

std::vector<double> residual_of(std::span<const double> a, std::size_t rows, std::span<const double> b,
                                const std::vector<double>& z) {
  std::vector<double> r(b.begin(), b.end());
  for (std::size_t c = 0; c < z.size(); ++c)
    for (std::size_t i = 0; i < rows; ++i) r[i] -= a[c * rows + i] * z[c];
  return r;
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

double inf_norm(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

std::string variable_name(const std::vector<std::string>& names, int i) {
  return static_cast<std::size_t>(i) < names.size() ? names[static_cast<std::size_t>(i)]
                                                     : "x" + std::to_string(i + 1);
}

std::string multiplier_name(const Multiplier& m, const std::vector<std::string>& names,
                            const std::vector<std::string>& constraint_names) {
  switch (m.kind) {
    case Multiplier::Kind::constraint:
      return constraint_label(m.index, constraint_names);
    case Multiplier::Kind::lower_bound:
      return "lower bound of " + variable_name(names, m.index);
    case Multiplier::Kind::upper_bound:
      return "upper bound of " + variable_name(names, m.index);
  }
  return "";
}

/// The first violation past its tolerance (largest excess over the tolerance wins).
struct Feasibility {
  double violation = 0, allowed = 0, excess = 0;
  std::string label, tolerance_name;
  void consider(double value, double tolerance, const std::string& what, const char* name) {
    if (value > tolerance && value - tolerance > excess)
      violation = value, allowed = tolerance, excess = value - tolerance, label = what, tolerance_name = name;
  }
};

/// "feasible within CONMIN's CTMIN = 0.004: g2 = +0.00144 (lower CTMIN for ...)": the constraints
/// CONMIN counts as satisfied although g_j > 0, worst first (at most three named).
std::string tolerated_text(const PointDerivatives& p, const VerdictTolerances& tol, const std::vector<int>& tolerated,
                           const std::vector<std::string>& constraint_names) {
  bool any_linear = false, any_nonlinear = false;
  std::string list;
  for (std::size_t k = 0; k < tolerated.size(); ++k) {
    const auto j = static_cast<std::size_t>(tolerated[k]);
    (j < p.linear.size() && p.linear[j] ? any_linear : any_nonlinear) = true;
    if (k < 3) list += std::string(k ? ", " : "") + constraint_label(tolerated[k], constraint_names) + " = " +
                       format("%+.3g", p.g[j]);
  }
  if (tolerated.size() > 3) list += " and " + std::to_string(tolerated.size() - 3) + " more";
  std::string within;
  if (any_nonlinear) within = "CONMIN's CTMIN = " + format("%.3g", tol.feasibility);
  if (any_linear) within += std::string(within.empty() ? "" : " / ") + "CTLMIN = " + format("%.3g", tol.feasibility_linear);
  const char* option = any_nonlinear ? "CTMIN" : "CTLMIN";
  return "feasible within " + within + ": " + list + " (strictly violated; lower " + option +
         " for a design with g <= 0)";
}

/// ": the nearest constraint, g1, has g = -0.094 and multiplier 0": what the student looks for
/// when no multiplier is positive ("" without constraints).
std::string nearest_text(const PointDerivatives& p, const std::vector<std::string>& constraint_names) {
  if (p.g.empty()) return "";
  std::size_t nearest = 0;
  for (std::size_t j = 1; j < p.g.size(); ++j)
    if (p.g[j] > p.g[nearest]) nearest = j;
  return ": the nearest constraint, " + constraint_label(static_cast<int>(nearest), constraint_names) + ", has g = " +
         format("%.3g", p.g[nearest]) + " and multiplier 0";
}

}  // namespace

std::vector<double> nonnegative_least_squares(std::span<const double> a, std::size_t rows,
                                              std::span<const double> b) {
  if (rows == 0 || a.size() % rows != 0 || b.size() != rows)
    throw std::invalid_argument("nonnegative_least_squares: A must have rows x columns entries, b rows");
  const std::size_t n = a.size() / rows;
  std::vector<double> z(n, 0.0);
  if (n == 0) return z;
  std::vector<bool> passive(n, false);
  double scale = 0;
  for (double v : a) scale = std::max(scale, std::abs(v));
  double bscale = 0;
  for (double v : b) bscale = std::max(bscale, std::abs(v));
  const double tol = 10.0 * std::numeric_limits<double>::epsilon() * std::max(scale, 1e-300) *
                     std::max(bscale, 1e-300) * static_cast<double>(rows + n);
  for (std::size_t outer = 0; outer < 3 * n + 3; ++outer) {
    // Dual vector w = A'(b - Az): the steepest-descent direction of the half squared residual.
    const auto r = residual_of(a, rows, b, z);
    std::size_t best = n;
    double wmax = tol;
    for (std::size_t c = 0; c < n; ++c) {
      if (passive[c]) continue;
      double w = 0;
      for (std::size_t i = 0; i < rows; ++i) w += a[c * rows + i] * r[i];
      if (w > wmax) wmax = w, best = c;
    }
    if (best == n) break;  // Kuhn-Tucker conditions of the NNLS hold
    passive[best] = true;
    for (std::size_t inner = 0; inner < 3 * n + 3; ++inner) {
      std::vector<std::size_t> cols;
      for (std::size_t c = 0; c < n; ++c)
        if (passive[c]) cols.push_back(c);
      const auto sol = least_squares_on(a, rows, b, cols);
      bool all_positive = true;
      for (double v : sol) all_positive = all_positive && v > 0;
      if (all_positive) {
        std::fill(z.begin(), z.end(), 0.0);
        for (std::size_t k = 0; k < cols.size(); ++k) z[cols[k]] = sol[k];
        break;
      }
      // Step from z towards the unconstrained solution until the first passive entry hits 0.
      double step = 1.0;
      for (std::size_t k = 0; k < cols.size(); ++k)
        if (sol[k] <= 0) step = std::min(step, z[cols[k]] / (z[cols[k]] - sol[k]));
      for (std::size_t k = 0; k < cols.size(); ++k) {
        const std::size_t c = cols[k];
        z[c] += step * (sol[k] - z[c]);
        if (z[c] <= tol) {
          z[c] = 0;
          passive[c] = false;
        }
      }
      if (std::none_of(passive.begin(), passive.end(), [](bool p) { return p; })) break;
    }
  }
  return z;
}

Verdict first_order_verdict(const PointDerivatives& p, const VerdictTolerances& tol,
                            const std::vector<std::string>& names, const std::vector<std::string>& constraint_names) {
  const std::size_t n = p.x.size();
  if (p.df.size() != n || p.dg.size() != p.g.size())
    throw std::invalid_argument("first_order_verdict: gradient sizes do not match x and g");
  const bool bounded = !p.lower.empty();
  Verdict v;
  KktCheck& k = v.kkt;
  // Primal feasibility, each constraint against the thickness CONMIN itself allowed it (CTMIN,
  // CTLMIN); `beyond` is the first violation past its tolerance, by how far past it.
  Feasibility beyond;
  for (std::size_t j = 0; j < p.g.size(); ++j) {
    const auto label = constraint_label(static_cast<int>(j), constraint_names);
    if (p.g[j] > k.max_violation) k.max_violation = p.g[j], k.worst_violated = label;
    const bool linear = j < p.linear.size() && p.linear[j];
    const double allowed = linear ? tol.feasibility_linear : tol.feasibility;
    if (p.g[j] > 0 && p.g[j] <= allowed) k.tolerated.push_back(static_cast<int>(j));
    beyond.consider(p.g[j], allowed, label, linear ? "CONMIN's CTLMIN" : "CONMIN's CTMIN");
  }
  std::stable_sort(k.tolerated.begin(), k.tolerated.end(),
                   [&p](int a, int b) { return p.g[static_cast<std::size_t>(a)] > p.g[static_cast<std::size_t>(b)]; });
  std::vector<Multiplier> candidates;
  for (std::size_t j = 0; j < p.g.size(); ++j)
    if (p.g[j] >= -tol.active) candidates.push_back({Multiplier::Kind::constraint, static_cast<int>(j), 0, p.g[j]});
  if (bounded) {
    for (std::size_t i = 0; i < n; ++i) {
      const double lo = p.lower[i] - p.x[i], up = p.x[i] - p.upper[i];
      const auto name = variable_name(names, static_cast<int>(i));
      if (lo > k.max_violation) k.max_violation = lo, k.worst_violated = name + " >= lower bound";
      if (up > k.max_violation) k.max_violation = up, k.worst_violated = name + " <= upper bound";
      beyond.consider(lo, tol.bound_feasibility, name + " >= lower bound", "the bound tolerance");
      beyond.consider(up, tol.bound_feasibility, name + " <= upper bound", "the bound tolerance");
      if (lo >= -tol.active_bound * std::max(1.0, std::abs(p.lower[i])))
        candidates.push_back({Multiplier::Kind::lower_bound, static_cast<int>(i), 0, lo});
      if (up >= -tol.active_bound * std::max(1.0, std::abs(p.upper[i])))
        candidates.push_back({Multiplier::Kind::upper_bound, static_cast<int>(i), 0, up});
    }
  }
  // Stationarity: NNLS of J lambda = -grad f.
  std::vector<double> jac(n * candidates.size(), 0.0), rhs(n);
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const auto& m = candidates[c];
    if (m.kind == Multiplier::Kind::constraint)
      for (std::size_t i = 0; i < n; ++i) jac[c * n + i] = p.dg[static_cast<std::size_t>(m.index)][i];
    else
      jac[c * n + static_cast<std::size_t>(m.index)] = m.kind == Multiplier::Kind::upper_bound ? 1.0 : -1.0;
  }
  for (std::size_t i = 0; i < n; ++i) rhs[i] = -p.df[i];
  const auto lambda = candidates.empty() ? std::vector<double>{} : nonnegative_least_squares(jac, n, rhs);
  k.residual = p.df;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    candidates[c].value = lambda[c];
    for (std::size_t i = 0; i < n; ++i) k.residual[i] += jac[c * n + i] * lambda[c];
  }
  k.multipliers = candidates;
  k.gradient_norm = inf_norm(p.df);
  k.stationarity = inf_norm(k.residual);
  // Per unit of each variable's own size (max(1, |x_i|)): a variable in the thousands with a
  // tiny derivative still changes f by r_i*|x_i| over its range, so an absolute test in badly
  // scaled variables would pass points that are far from optimal.
  double scaled_residual = 0, scaled_gradient = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double size = std::max(1.0, std::abs(p.x[i]));
    scaled_residual = std::max(scaled_residual, std::abs(k.residual[i]) * size);
    scaled_gradient = std::max(scaled_gradient, std::abs(p.df[i]) * size);
  }
  k.stationarity_relative = scaled_residual / std::max(1.0, scaled_gradient);
  const Multiplier* worst_comp = nullptr;
  for (const auto& m : k.multipliers) {
    const double c = std::abs(m.value * std::min(m.slack, 0.0));
    if (c > k.complementarity) k.complementarity = c, worst_comp = &m;
  }
  k.complementarity_relative = k.complementarity / std::max(1.0, std::abs(p.f));

  // The plain answer, the most basic failure first.
  if (!beyond.label.empty()) {
    v.kind = VerdictKind::infeasible;
    v.text = "infeasible by " + format("%.3g", beyond.violation) + " (" + beyond.label + " exceeds its limit by " +
             format("%.3g", beyond.violation) + "; the tolerance, " + beyond.tolerance_name + ", is " +
             format("%.3g", beyond.allowed) + ")";
  } else if (k.stationarity_relative > tol.stationarity) {
    v.kind = VerdictKind::not_optimal;
    std::string active;
    for (const auto& m : k.multipliers)
      if (m.value > 0) active += std::string(active.empty() ? "" : ", ") + multiplier_name(m, names, constraint_names);
    v.text = "stopped, not an optimum: the objective still decreases along a feasible direction "
             "(stationarity residual " + format("%.3g", k.stationarity) + ", " +
             format("%.3g", 100.0 * k.stationarity_relative) + "% of the objective's own sensitivity; " +
             (active.empty() ? "no active constraint or bound can balance grad f" + nearest_text(p, constraint_names)
                             : "the multipliers of " + active + " cannot balance grad f") + ")";
  } else if (k.complementarity_relative > tol.complementarity) {
    v.kind = VerdictKind::not_optimal;
    v.text = "stopped, not an optimum: " + multiplier_name(*worst_comp, names, constraint_names) + " has multiplier " +
             format("%.3g", worst_comp->value) + " although it is not tight (slack " + format("%.3g", worst_comp->slack) +
             "; complementarity " + format("%.3g", k.complementarity) + ")";
  } else {
    v.kind = VerdictKind::kkt_point;
    v.text = "KKT point within tolerance";
  }
  if (v.kind != VerdictKind::infeasible && !k.tolerated.empty())
    v.text += "; " + tolerated_text(p, tol, k.tolerated, constraint_names);
  return v;
}

void central_difference_gradients(const PointFunction& values, std::span<const double> x, int ncon,
                                  std::vector<double>& df, std::vector<std::vector<double>>& dg) {
  const std::size_t n = x.size(), m = static_cast<std::size_t>(ncon);
  df.assign(n, 0.0);
  dg.assign(m, std::vector<double>(n, 0.0));
  std::vector<double> y(x.begin(), x.end()), gp(m), gm(m);
  const double cbrt_eps = std::cbrt(std::numeric_limits<double>::epsilon());
  for (std::size_t i = 0; i < n; ++i) {
    const double h = cbrt_eps * std::max(1.0, std::abs(x[i]));
    double fp = 0, fm = 0;
    y[i] = x[i] + h;
    const double hp = y[i] - x[i];  // the step actually representable
    values(y, fp, gp);
    y[i] = x[i] - h;
    const double hm = x[i] - y[i];
    values(y, fm, gm);
    y[i] = x[i];
    bool finite = std::isfinite(fp) && std::isfinite(fm);
    for (std::size_t j = 0; j < m; ++j) finite = finite && std::isfinite(gp[j]) && std::isfinite(gm[j]);
    if (!finite)
      throw std::runtime_error("central difference in variable " + std::to_string(i + 1) +
                               ": a function is NaN or Inf at x +- " + format("%.3g", h) + " e_" +
                               std::to_string(i + 1));
    df[i] = (fp - fm) / (hp + hm);
    for (std::size_t j = 0; j < m; ++j) dg[j][i] = (gp[j] - gm[j]) / (hp + hm);
  }
}

std::vector<GradientMismatch> compare_gradients(std::span<const double> df_supplied,
                                                const std::vector<std::vector<double>>& dg_supplied,
                                                std::span<const double> df_central,
                                                const std::vector<std::vector<double>>& dg_central,
                                                double tolerance, std::size_t limit) {
  std::vector<GradientMismatch> out;
  auto compare = [&](int function, std::span<const double> a, std::span<const double> c) {
    if (a.empty()) return;
    for (std::size_t i = 0; i < a.size() && i < c.size(); ++i) {
      const double error = std::abs(a[i] - c[i]) / std::max(1.0, std::abs(c[i]));
      if (!(error <= tolerance)) out.push_back({function, static_cast<int>(i), a[i], c[i], error});
    }
  };
  compare(-1, df_supplied, df_central);
  for (std::size_t j = 0; j < dg_supplied.size() && j < dg_central.size(); ++j)
    compare(static_cast<int>(j), dg_supplied[j], dg_central[j]);
  std::stable_sort(out.begin(), out.end(), [](const auto& l, const auto& r) { return l.error > r.error; });
  if (out.size() > limit) out.resize(limit);
  return out;
}

}  // namespace conmin
