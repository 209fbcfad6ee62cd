// CNMN05: the usable-feasible direction (Zoutendijk's problem when no active constraint is
// violated, the modified method with PHI otherwise), and CNMN08, which solves its complementarity
// form B u + v = c, u, v >= 0, u'v = 0 by principal pivoting.
#include <algorithm>
#include <cmath>

#include "direction_kernels.hpp"
#include "state.hpp"

namespace conmin::detail {

void State::feasible_direction() {
  const int n = ndv;
  const int row_theta = n;     // NDV1: push-off factors
  const int row_norm = n + 1;  // NDV2: gradient norms
  nvc = 0;
  double thmax = 0.;
  const double ct1 = 1. / std::abs(eff.ct);
  const double ct2 = 1. / std::abs(eff.ctl);
  const double ctam_local = std::abs(eff.ctmin);
  const double ctbm_local = std::abs(eff.ctlmin);
  auto linearity = [&](int nci) {
    return nci <= ncon ? isc[static_cast<std::size_t>(nci - 1)] : 1;
  };
  // Push-off factors theta = THETA*(1 + c/|CT|)^2 (capped at 50; 0 for active, satisfied linear
  // rows), and unit constraint gradients with the norm kept in row NDV2.
  for (int k = 0; k < nac; ++k) {
    const int nci = ic[static_cast<std::size_t>(k)];
    const int ncj = linearity(nci);
    const double c1 = g[static_cast<std::size_t>(nci - 1)];
    const double ctd = ncj <= 0 ? ct1 : ct2;
    const double ctc = ncj <= 0 ? ctam_local : ctbm_local;
    if (c1 > ctc) ++nvc;
    double tht = 0.;
    const double gg = 1. + ctd * c1;
    if (ncj == 0 || c1 > ctc) tht = eff.theta * gg * gg;
    if (tht > 50.) tht = 50.;
    if (tht > thmax) thmax = tht;
    A(row_theta, k) = tht;
    A(row_norm, k) = 1.;
    if (nci > ncon) continue;
    double norm2 = 0.;
    for (int i = 0; i < n; ++i) norm2 = norm2 + A(i, k) * A(i, k);
    if (norm2 < 1.0e-20) norm2 = 1.0e-20;
    const double norm = std::sqrt(norm2);
    A(row_norm, k) = norm;
    const double r = 1. / norm;
    for (int i = 0; i < n; ++i) A(i, k) = r * A(i, k);
  }
  // Delete constraints with a zero gradient (conmin/README.md, quirk 12.11: re-examine the same
  // index after a shift; THMAX is not recomputed).
  for (int k = 0; k < nac;) {
    if (A(row_norm, k) > 1.0e-6) {
      ++k;
      continue;
    }
    if (report.at(2)) {
      report.line("     ** CONSTRAINT" + fortran_i(ic[static_cast<std::size_t>(k)], 5) +
                  " HAS ZERO GRADIENT");
      report.line("     DELETED FROM ACTIVE SET");
    }
    --nac;
    for (int j = k; j < nac; ++j) {
      ic[static_cast<std::size_t>(j)] = ic[static_cast<std::size_t>(j) + 1];
      for (int r = 0; r <= row_norm; ++r) A(r, j) = A(r, j + 1);
    }
  }
  if (nac <= 0) return;
  const int nac1 = nac;  // 0-based column NAC+1 holds the objective gradient
  nvc = 0;
  for (int k = 0; k < nac; ++k) {
    const int nci = ic[static_cast<std::size_t>(k)];
    const double ctc = linearity(nci) > 0 ? ctbm_local : ctam_local;
    if (g[static_cast<std::size_t>(nci - 1)] > ctc) ++nvc;
  }
  // Unit objective gradient in column NAC+1.
  double norm2 = 0.;
  for (int i = 0; i < n; ++i)
    norm2 = norm2 + df[static_cast<std::size_t>(i)] * df[static_cast<std::size_t>(i)];
  if (norm2 < 1.0e-20) norm2 = 1.0e-20;
  const double rdf = 1. / std::sqrt(norm2);
  for (int i = 0; i < n; ++i) A(i, nac1) = rdf * df[static_cast<std::size_t>(i)];
  int ndb = 0;
  if (nvc == 0) {
    // Classical (Zoutendijk) method: the objective row has theta = 1.
    ndb = nac + 1;
    A(row_theta, ndb - 1) = 1.;
    for (int k = 0; k < ndb; ++k) c[static_cast<std::size_t>(k)] = -A(row_theta, k);
  } else {
    // Modified method: beta weighted by PHI; thetas scaled to a maximum of one.
    ndb = nac;
    A(row_theta, nac1) = -phi;
    if (thmax > lit(0.00001f)) thmax = 1. / thmax;
    for (int k = 0; k < ndb; ++k) A(row_theta, k) = A(row_theta, k) * thmax;
    for (int k = 0; k < ndb; ++k) {
      double ck = 0.;
      for (int r = 0; r <= row_theta; ++r) ck = ck + A(r, k) * A(r, nac1);
      c[static_cast<std::size_t>(k)] = ck;
    }
  }
  // [120] B = -A'A over rows 1..NDV+1 (each entry the legacy ordered sum; direction_kernels).
  // B is rebuilt at every call, so it is stored compactly (leading dimension NDB) in storage
  // that grows to the largest NDB seen and is never cleared.
  ldb = static_cast<std::size_t>(ndb);
  grow_to(b, ldb * ldb);
  grow_to(pivot_multipliers, ldb);
  negated_gram(a.data(), lda, row_theta + 1, ndb, b.data(), ldb, gram_pack);
  const int ner = solve_direction_lcp(ndb);
  if (report.at(2) && ner > 0) {
    report.blank_lines(1);
    report.line();
    report.line("     * * DIRECTION FINDING PROCESS DID NOT CONVERGE");
    report.line("     * * S-VECTOR MAY NOT BE VALID");
  }
  // The direction s = -(objective term) - sum_k a_k u_k, and beta = S(NDV+1).
  // [140] Each s_i is the legacy chain over k = 1..NDB; the chains advance together, column by
  // column of A (contiguous), and SLOPE then sums s_i DF_i in i order as the legacy loop does.
  const auto un = static_cast<std::size_t>(n);
  for (std::size_t i = 0; i < un; ++i) s[i] = nvc > 0 ? -A(static_cast<int>(i), nac1) : 0.;
  for (int k = 0; k < ndb; ++k) {
    const double ck = c[static_cast<std::size_t>(k)];
    const double* column = &A(0, k);
    for (std::size_t i = 0; i < un; ++i) s[i] = s[i] - column[i] * ck;
  }
  slope = 0.;
  for (std::size_t i = 0; i < un; ++i) slope = slope + s[i] * df[i];
  s[un] = 1.;
  if (nvc > 0) s[un] = -A(row_theta, nac1);
  for (int k = 0; k < ndb; ++k) s[un] = s[un] - A(row_theta, k) * c[static_cast<std::size_t>(k)];
  // [172-176] Safety check (1981): s must not point into an active constraint.
  for (int k = 0; k < nac; ++k) {
    const double* column = &A(0, k);
    double sg = 0.;
    for (std::size_t i = 0; i < un; ++i) sg = sg + s[i] * column[i];
    if (sg > 1.0e-04) {
      if (report.at(2)) {
        report.line("     ** CALCULATED S-VECTOR IS NOT FEASIBLE");
        report.line("     BETA IS SET TO ZERO");
      }
      s[un] = 0.;
      nvc = 0;
      return;
    }
  }
  // Normalise to max |s_i| = 1.
  double s1 = 0.;
  for (std::size_t i = 0; i < un; ++i) {
    const double si = std::abs(s[i]);
    if (si > s1) s1 = si;
  }
  if (s1 < 1.0e-04) return;
  s1 = 1. / s1;
  for (std::size_t i = 0; i < un; ++i) s[i] = s1 * s[i];
  slope = s1 * slope;
  s[un] = s1 * s[un];
}

int State::solve_direction_lcp(int ndb) {
  // CNMN08. MS1 marks the basic variables (u_k or v_k); NER = 1 when 5*NDB pivots did not
  // converge, in which case C keeps the pivoted right-hand side (conmin/README.md, quirk 12.19).
  auto C = [&](int k) -> double& { return c[static_cast<std::size_t>(k)]; };
  auto MS = [&](int k) -> int& { return ms1[static_cast<std::size_t>(k)]; };
  const int m2 = 2 * ndb;
  double eps = -1.0e+10;
  double cbmin = 0.;
  for (int k = 0; k < ndb; ++k) {
    const double bi = B(k, k);
    double cbmax = 0.;
    if (bi < -1.0e-6) cbmax = C(k) / bi;
    if (bi > eps) eps = bi;
    if (cbmax > cbmin) cbmin = cbmax;
    MS(k) = 0;
  }
  eps = lit(.0001f) * eps;
  if (eps < -1.0e-03) eps = -1.0e-03;
  if (eps > lit(-.0001f)) eps = lit(-.0001f);
  cbmin = cbmin * 1.0e-6;
  if (cbmin < 1.0e-05) cbmin = 1.0e-05;
  const int nmax = 5 * ndb;
  for (int iter1 = 1; iter1 <= nmax; ++iter1) {
    // Entering variable: the largest c_k/B_kk among the admissible rows.
    double cbmax = lit(.9f) * cbmin;
    int ichk = -1;
    for (int k = 0; k < ndb; ++k) {
      const double c1 = C(k);
      const double bi = B(k, k);
      if (bi > eps || c1 > -1.0e-05) continue;
      const double cb = c1 / bi;
      if (cb <= cbmax) continue;
      ichk = k;
      cbmax = cb;
    }
    if (cbmax < cbmin || ichk < 0) {
      // Converged: unpack u into C (B's first column as scratch).
      for (int k = 0; k < ndb; ++k) B(k, 0) = C(k);
      for (int k = 0; k < ndb; ++k) {
        C(k) = 0.;
        const int j = MS(k);
        if (j > 0) C(k) = B(j - 1, 0);
        if (C(k) < 0.) C(k) = 0.;
      }
      return 0;
    }
    // Update the basis markers (1-based values as in the legacy MS1).
    int jj = ichk + 1;
    if (MS(jj - 1) == 0) jj = ichk + 1 + ndb;
    int kk = jj + ndb;
    if (kk > m2) kk = jj - ndb;
    MS(kk - 1) = ichk + 1;
    MS(jj - 1) = 0;
    // [40-60] Pivot on B(ichk, ichk) (column by column; direction_kernels).
    pivot(b.data(), ldb, ndb, ichk, c.data(), cbmax, pivot_multipliers.data());
  }
  return 1;
}

}  // namespace conmin::detail
