// CONMIN set-up: checking the problem, the legacy defaults and "zero means default" rules [50],
// the internal initial values [50-70], the bound checks [70-110] and the scaling set-up [110-150].
#include <algorithm>
#include <charconv>
#include <iterator>
#include <cmath>
#include <ostream>
#include <stdexcept>
#include <string>

#include "state.hpp"

namespace conmin::detail {

double promoted_literal(float v) {
  // The shortest decimal that reads back as this float is the literal as written in the
  // source (".01"); the promoted build reads that decimal as a double.
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  double d = 0;
  std::from_chars(buf, res.ptr, d);
  return d;
}

namespace {

/// Throws std::invalid_argument with message() when !ok; the message is only built then.
template <class Message>
void require(bool ok, Message&& message) {
  if (!ok) throw std::invalid_argument(message());
}

}  // namespace

State::State(ProblemSetup setup, Options options, std::ostream* out)
    : given(options), eff(options), constants(options.constants), report(out, options.iprint) {
  ndv = setup.ndv;
  ncon = setup.ncon;
  require(ndv >= 1, [&] {
    return std::string("NDV (number of design variables) must be >= 1, got " + std::to_string(ndv));
  });
  require(ncon >= 0, [&] {
    return std::string("NCON (number of constraints) must be >= 0, got " + std::to_string(ncon));
  });
  require(static_cast<int>(setup.x0.size()) == ndv, [&] {
    return std::string("X (start point) must have NDV = " + std::to_string(ndv) + " entries, got " +
                       std::to_string(setup.x0.size()));
  });
  require(setup.lower.size() == setup.upper.size(),
          [&] { return std::string("VLB and VUB (bounds) must both be given or both be empty"); });
  require(setup.lower.empty() || static_cast<int>(setup.lower.size()) == ndv, [&] {
    return std::string("VLB/VUB (bounds) must have NDV = " + std::to_string(ndv) + " entries");
  });
  require(setup.isc.empty() || static_cast<int>(setup.isc.size()) == ncon, [&] {
    return std::string("ISC (linear-constraint flags) must have NCON = " + std::to_string(ncon) +
                       " entries");
  });
  check_controls(options);
  require(options.nscal >= 0 || static_cast<int>(options.scal.size()) == ndv, [&] {
    return std::string("SCAL must have NDV = " + std::to_string(ndv) + " entries when NSCAL < 0");
  });
  for (double v : setup.x0)
    require(std::isfinite(v), [&] { return std::string("X (start point) must be finite"); });
  for (std::size_t i = 0; i < setup.lower.size(); ++i)
    require(!std::isnan(setup.lower[i]) && !std::isnan(setup.upper[i]), [&] {
      return std::string("VLB/VUB (bounds) must not be NaN (variable " + std::to_string(i + 1) +
                         ")");
    });
  nside = setup.lower.empty() ? 0 : 1;

  // Dimensions (N1..N5); only N3 matters to the algorithm (NAC >= N3 terminates).
  n1 = options.n1 > 0 ? options.n1 : ndv + 2;
  n2 = options.n2 > 0 ? options.n2 : ncon + 2 * ndv;
  n3 = options.n3 > 0 ? options.n3 : ncon + 2 * ndv + 1;
  n4 = options.n4 > 0 ? options.n4 : std::max(n3, ndv);
  n5 = options.n5 > 0 ? options.n5 : 2 * n4;
  require(n1 >= ndv + 2,
          [&] { return std::string("N1 must be >= NDV+2 = " + std::to_string(ndv + 2)); });
  require(n2 >= ncon + 2 * ndv, [&] {
    return std::string("N2 must be >= NCON+2*NDV = " + std::to_string(ncon + 2 * ndv));
  });
  require(n3 >= 1, [&] { return std::string("N3 must be >= 1"); });
  require(n4 >= std::max(n3, ndv), [&] { return std::string("N4 must be >= max(N3, NDV)"); });
  require(n5 >= 2 * n4, [&] { return std::string("N5 must be >= 2*N4"); });
  eff.n1 = n1;
  eff.n2 = n2;
  eff.n3 = n3;
  eff.n4 = n4;
  eff.n5 = n5;

  allocate_work_arrays(setup.x0, setup.lower, setup.upper, setup.isc);
  if (options.nscal < 0) std::copy(options.scal.begin(), options.scal.end(), scal.begin());
}

void State::allocate_work_arrays(std::span<const double> x0, std::span<const double> lower,
                                 std::span<const double> upper, std::span<const int> isc0) {
  const auto un = static_cast<std::size_t>(ndv);
  const auto um = static_cast<std::size_t>(ncon);
  const auto u2 = static_cast<std::size_t>(n2);
  const auto u3 = static_cast<std::size_t>(n3);
  // Sized as the legacy argument list declares them (plus one spare column of A for the
  // objective column NAC+1, which CNMN05 writes when NAC = N3-1, and at least one column per
  // constraint for Solver::constraint_gradient_target), zero-filled except A.
  lda = un + 2;
  const std::size_t sizes[] = {un, lower.size(), upper.size(), u2, un, un, un + 1, u2, u2,
                               std::max<std::size_t>(static_cast<std::size_t>(n4), u3 + 1), un};
  for (std::size_t n : sizes) doubles.reserve(n);
  const std::size_t a_size = lda * std::max(u3 + 1, um);
  doubles.reserve(a_size);
  doubles.allocate();
  Array<double>* const double_arrays[] = {&x, &vlb, &vub, &g, &scal, &df, &s, &g1, &g2, &c, &x_out};
  for (std::size_t k = 0; k < std::size(sizes); ++k) *double_arrays[k] = doubles.array(sizes[k]);
  a = {doubles.raw(a_size), a_size};
  std::copy(x0.begin(), x0.end(), x.begin());
  std::copy(lower.begin(), lower.end(), vlb.begin());
  std::copy(upper.begin(), upper.end(), vub.begin());
  std::fill(scal.begin(), scal.end(), 1.0);
  std::copy(x.begin(), x.end(), x_out.begin());

  const std::size_t ms1_size = static_cast<std::size_t>(std::max(n5, 2 * (n3 + 1)) + n3 + 1);
  const std::size_t int_sizes[] = {u2, u3 + 1, ms1_size, um, um, um, 2 * un};
  for (std::size_t n : int_sizes) ints.reserve(n);
  ints.allocate();
  isc = ints.array(u2);
  ic = ints.array(u3 + 1);
  ms1 = ints.array(ms1_size);
  std::copy(isc0.begin(), isc0.end(), isc.begin());
  // The lists of constraints (at most NCON each) and of active bounds (at most two per variable).
  wanted = {ints.raw(um), um};
  final_active = {ints.raw(um), um};
  final_violated = {ints.raw(um), um};
  final_side = {ints.raw(2 * un), 2 * un};
}

const std::vector<Substitution>& State::substitution_list() const {
  if (substitutions.size() != note_count) {
    substitutions.clear();
    for (std::size_t k = 0; k < note_count; ++k) {
      const SubstitutionNote& n = notes[k];
      substitutions.push_back({n.name, n.given, n.used, n.rule});
    }
  }
  return substitutions;
}

void State::apply_defaults() {
  auto note = [&](const char* name, double given_value, double used, const char* rule) {
    note_substitution(name, given_value, used, rule);
  };
  // [50] ... the defaults, in code order (all literals single precision).
  if (eff.itrm <= 0) {
    note("ITRM", eff.itrm, 3, "ITRM <= 0 -> 3");
    eff.itrm = 3;
  }
  if (eff.itmax <= 0) {
    note("ITMAX", eff.itmax, 20, "ITMAX <= 0 -> 20");
    eff.itmax = 20;
  }
  if (eff.icndir == 0) {
    note("ICNDIR", 0, ndv + 1, "ICNDIR = 0 -> NDV+1");
    eff.icndir = ndv + 1;
  }
  if (eff.delfun <= 0.) {
    note("DELFUN", eff.delfun, lit(.0001f), "DELFUN <= 0 -> 0.0001");
    eff.delfun = lit(.0001f);
  }
  const double ct_given = eff.ct;
  eff.ct = -std::abs(eff.ct);
  if (eff.ct >= 0.) {
    note("CT", ct_given, lit(-.1f), "CT = 0 -> -0.1");
    eff.ct = lit(-.1f);
  } else if (ct_given > 0) {
    note("CT", ct_given, eff.ct, "CT -> -ABS(CT)");
  }
  eff.ctmin = std::abs(eff.ctmin);
  if (eff.ctmin <= 0.) {
    note("CTMIN", given.ctmin, lit(.004f), "CTMIN <= 0 -> 0.004");
    eff.ctmin = lit(.004f);
  }
  const double ctl_given = eff.ctl;
  eff.ctl = -std::abs(eff.ctl);
  if (eff.ctl >= 0.) {
    note("CTL", ctl_given, lit(-0.01f), "CTL = 0 -> -0.01");
    eff.ctl = lit(-0.01f);
  } else if (ctl_given > 0) {
    note("CTL", ctl_given, eff.ctl, "CTL -> -ABS(CTL)");
  }
  eff.ctlmin = std::abs(eff.ctlmin);
  if (eff.ctlmin <= 0.) {
    note("CTLMIN", given.ctlmin, lit(.001f), "CTLMIN <= 0 -> 0.001");
    eff.ctlmin = lit(.001f);
  }
  if (eff.theta <= 0.) {
    note("THETA", eff.theta, 1., "THETA <= 0 -> 1.0");
    eff.theta = 1.;
  }
  if (eff.abobj1 <= 0.) {
    note("ABOBJ1", eff.abobj1, lit(.1f), "ABOBJ1 <= 0 -> 0.1");
    eff.abobj1 = lit(.1f);
  }
  if (eff.alphax <= 0.) {
    note("ALPHAX", eff.alphax, lit(.1f), "ALPHAX <= 0 -> 0.1");
    eff.alphax = lit(.1f);
  }
  if (eff.fdch <= 0.) {
    note("FDCH", eff.fdch, lit(.01f), "FDCH <= 0 -> 0.01");
    eff.fdch = lit(.01f);
  }
  if (eff.fdchm <= 0.) {
    note("FDCHM", eff.fdchm, lit(.01f), "FDCHM <= 0 -> 0.01");
    eff.fdchm = lit(.01f);
  }
  if (given.phi != 0.) note("PHI", given.phi, 5., "PHI is internal: always starts at 5");
}

void State::initialise_internals() {
  infog = 0;
  iter = 0;
  jdir = 0;
  iobj = 0;
  kobj = 0;
  kcount = 0;
  ncal = {0, 0};
  nac = 0;
  nfeas = 0;
  mscal = eff.nscal;
  // DCT = (CTMIN/ABS(CT))**(1/ITRM), with 1/ITRM formed in double from the integer.
  double ct1 = eff.itrm;
  ct1 = 1. / ct1;
  dct = std::pow(eff.ctmin / std::abs(eff.ct), ct1);
  dctl = std::pow(eff.ctlmin / std::abs(eff.ctl), ct1);
  phi = 5.;
  abobj = eff.abobj1;
  ncobj = 0;
  ctam = std::abs(eff.ctmin);
  ctbm = std::abs(eff.ctlmin);
  nlnc = 0;
  for (int j = 0; j < ncon; ++j)
    if (isc[static_cast<std::size_t>(j)] > 0) ++nlnc;
}

void State::enforce_bounds() {
  if (nside == 0) return;
  for (std::size_t i = 0; i < static_cast<std::size_t>(ndv); ++i) {
    const int number = static_cast<int>(i) + 1;
    if (!(vlb[i] <= vub[i])) {
      const double xx = .5 * (vlb[i] + vub[i]);
      x[i] = xx;
      vlb[i] = xx;
      vub[i] = xx;
      if (report.always()) {
        report.blank_lines(2);
        report.line("\n     * * CONMIN DETECTS VLB(I).GT.VUB(I)");
        report.line("     FIX IS SET X(I)=VLB(I)=VUB(I) = .5*(VLB(I)+VUB(I) FOR I =" +
                    fortran_i(number, 5));
      }
    }
    if (x[i] - vlb[i] < 0.) {
      if (report.always()) {
        report.blank_lines(3);
        report.line("     * * CONMIN DETECTS INITIAL X(I).LT.VLB(I)");
        report.line("     X(I) =" + fortran_e(x[i], 12, 4) +
                    "  VLB(I) =" + fortran_e(vlb[i], 12, 4));
        report.line("     X(I) IS SET EQUAL TO VLB(I) FOR I =" + fortran_i(number, 5));
      }
      x[i] = vlb[i];
    } else if (vub[i] - x[i] < 0.) {
      if (report.always()) {
        report.blank_lines(3);
        report.line("     * * CONMIN DETECTS INITIAL X(I).GT.VUB(I)");
        report.line("     X(I) =" + fortran_e(x[i], 12, 4) +
                    "  VUB(I) =" + fortran_e(vub[i], 12, 4));
        report.line("     X(I) IS SET EQUAL TO VUB(I) FOR I =" + fortran_i(number, 5));
      }
      x[i] = vub[i];
    }
  }
}

void State::initialise_scaling() {
  if (eff.nscal == 0) return;
  if (eff.nscal > 0) {
    std::fill(scal.begin(), scal.end(), 1.);
    return;
  }
  // NSCAL < 0: the user's SCAL, applied as a multiplication by the reciprocal (conmin/README.md,
  // quirk 12.2).
  for (std::size_t i = 0; i < static_cast<std::size_t>(ndv); ++i) {
    double si = std::abs(scal[i]);
    if (si < 1.0e-20) si = 1.0e-5;
    scal[i] = si;
    si = 1. / si;
    x[i] = x[i] * si;
    if (nside == 0) continue;
    vlb[i] = vlb[i] * si;
    vub[i] = vub[i] * si;
  }
}

}  // namespace conmin::detail
