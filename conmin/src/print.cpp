// The legacy report blocks of CONMIN that need more than a line or two: the initial design
// information [160-270], the active/violated constraint lists [420-470], the gradients
// [530-570], the end of an iteration [730-790] and the final information [830-930].
#include <cmath>
#include <span>
#include <string>

#include "state.hpp"

namespace conmin::detail {

namespace {

std::string e145_row(std::initializer_list<double> v) {
  std::string text = " ";
  for (double x : v) text += "  " + fortran_e(x, 14, 5);
  return text;
}

std::string i8_row(std::initializer_list<int> v) {
  std::string text;
  for (int x : v) text += fortran_i(x, 8);
  return text;
}

}  // namespace

void State::print_initial_information() {
  const auto n = static_cast<std::size_t>(ndv);
  if (report.at(2)) {
    report.blank_lines(4);
    report.line(nside == 0 && ncon == 0 ? "     UNCONSTRAINED FUNCTION MINIMIZATION"
                                        : "     CONSTRAINED FUNCTION MINIMIZATION");
    report.line();
    report.line("     CONTROL PARAMETERS");
    report.line();
    report.line("     IPRINT  NDV    ITMAX    NCON    NSIDE  ICNDIR   NSCAL   NFDG");
    report.line(i8_row({eff.iprint, ndv, eff.itmax, ncon, nside, eff.icndir, eff.nscal, eff.nfdg}));
    report.line();
    report.line("     LINOBJ  ITRM     N1      N2      N3      N4      N5");
    report.line(i8_row({eff.linobj, eff.itrm, n1, n2, n3, n4, n5}));
    report.line();
    report.line("         CT              CTMIN           CTL             CTLMIN");
    report.line(e145_row({eff.ct, eff.ctmin, eff.ctl, eff.ctlmin}));
    report.line();
    report.line("         THETA           PHI             DELFUN          DABFUN");
    report.line(e145_row({eff.theta, phi, eff.delfun, eff.dabfun}));
    report.line();
    report.line("         FDCH            FDCHM           ALPHAX          ABOBJ1");
    report.line(e145_row({eff.fdch, eff.fdchm, eff.alphax, eff.abobj1}));
    if (nside != 0) {
      report.line();
      report.line("     LOWER BOUNDS ON DECISION VARIABLES (VLB)");
      report.numbered(vlb);
      report.line();
      report.line("     UPPER BOUNDS ON DECISION VARIABLES (VUB)");
      report.numbered(vub);
    }
    if (eff.nscal < 0) {
      report.line();
      report.line("     SCALING VECTOR (SCAL)");
      report.values(scal, 3, 7, 13, 4);
    }
    if (ncon != 0) {
      if (nlnc != 0 && nlnc != ncon) {
        report.line();
        report.line("     LINEAR CONSTRAINT IDENTIFIERS (ISC)");
        report.line("     NON-ZERO INDICATES LINEAR CONSTRAINT");
        for (int j = 0; j < ncon; j += 15) {
          std::string text = "   " + fortran_i(j + 1, 5) + ")  ";
          for (int k = j; k < ncon && k < j + 15; ++k)
            text += fortran_i(isc[static_cast<std::size_t>(k)], 5);
          report.line(text);
        }
      } else {
        report.line();
        report.line(nlnc == ncon ? "     ALL CONSTRAINTS ARE LINEAR"
                                 : "     ALL CONSTRAINTS ARE NON-LINEAR");
      }
    }
  }
  // [230]
  report.line();
  report.line();
  report.line("     INITIAL FUNCTION INFORMATION");
  report.line();
  report.line("     OBJ =" + fortran_e(obj, 15, 6));
  report.line();
  report.line("     DECISION VARIABLES (X-VECTOR)");
  for (std::size_t i = 0; i < n; ++i) g1[i] = x[i] * (eff.nscal != 0 ? scal[i] : 1.);
  report.numbered(std::span<const double>(g1.data(), n));
  if (ncon == 0) return;
  report.line();
  report.line("     CONSTRAINT VALUES (G-VECTOR)");
  report.numbered(std::span<const double>(g.data(), static_cast<std::size_t>(ncon)));
}

void State::print_active_and_violated() {
  std::vector<int> active, violated;
  for (int k = 0; k < nac; ++k) {
    const int j = ic[static_cast<std::size_t>(k)];
    if (j > ncon) continue;
    const double c1 = isc[static_cast<std::size_t>(j - 1)] > 0 ? ctbm : ctam;
    if (g[static_cast<std::size_t>(j - 1)] - c1 > 0.) {
      violated.push_back(j);
    } else {
      active.push_back(j);
    }
  }
  report.line();
  report.line("     THERE ARE" + fortran_i(static_cast<long>(active.size()), 5) +
              " ACTIVE CONSTRAINTS");
  if (!active.empty()) {
    report.line("     CONSTRAINT NUMBERS ARE");
    report.integers(active);
  }
  report.line();
  report.line("     THERE ARE" + fortran_i(static_cast<long>(violated.size()), 5) +
              " VIOLATED CONSTRAINTS");
  if (!violated.empty()) {
    report.line("     CONSTRAINT NUMBERS ARE");
    report.integers(violated);
  }
}

void State::print_gradients() {
  const auto n = static_cast<std::size_t>(ndv);
  report.line();
  report.line("     GRADIENT OF OBJ");
  report.numbered(std::span<const double>(df.data(), n));
  if (nac == 0) return;
  report.line();
  report.line("     GRADIENTS OF ACTIVE AND VIOLATED CONSTRAINTS");
  std::vector<double> column(n);
  for (int k = 0; k < nac; ++k) {
    const int m1 = ic[static_cast<std::size_t>(k)];
    const int m2 = m1 - ncon;
    if (m2 <= 0) {
      report.line("     CONSTRAINT NUMBER" + fortran_i(m1, 5));
    } else {
      // The side rows were listed in MS1 in the order they were added.
      report.line("     SIDE CONSTRAINT ON VARIABLE" +
                  fortran_i(std::abs(ms1[static_cast<std::size_t>(m2 - 1)]), 5));
    }
    for (std::size_t i = 0; i < n; ++i) column[i] = A(static_cast<int>(i), k);
    report.numbered(column);
    report.line(" ");
  }
}

void State::print_iteration_end(double objb) {
  const auto n = static_cast<std::size_t>(ndv);
  if (report.at(3)) {
    report.line();
    report.line("     CALCULATED ALPHA =" + fortran_e(alp, 14, 5));
  }
  if (!report.at(2)) return;
  if (!(objb > 0.)) {
    if (report.iprint() == 2) {
      report.blank_lines(4);
      report.line("     ITER =" + fortran_i(iter, 5) + "     OBJ =" + fortran_e(obj, 14, 5) +
                  "     NO CHANGE IN OBJ");
    } else {
      report.line();
      report.line("     OBJ =" + fortran_e(obj, 15, 6) + "     NO CHANGE ON OBJ");
    }
  } else if (report.iprint() == 2) {
    report.blank_lines(4);
    report.line("     ITER =" + fortran_i(iter, 5) + "     OBJ =" + fortran_e(obj, 14, 5));
  } else {
    report.line();
    report.line("     OBJ =" + fortran_e(obj, 15, 6));
  }
  report.line();
  report.line("     DECISION VARIABLES (X-VECTOR)");
  for (std::size_t i = 0; i < n; ++i) g1[i] = (eff.nscal != 0 ? scal[i] : 1.) * x[i];
  report.numbered(std::span<const double>(g1.data(), n));
  if (ncon == 0) return;
  report.line();
  report.line("     CONSTRAINT VALUES (G-VECTOR)");
  report.numbered(std::span<const double>(g.data(), static_cast<std::size_t>(ncon)));
}

void State::print_final_information() {
  const auto n = static_cast<std::size_t>(ndv);
  report.line("1");
  report.blank_lines(3);
  report.line("    FINAL OPTIMIZATION INFORMATION");
  report.line();
  report.line("     OBJ =" + fortran_e(obj, 15, 6));
  report.line();
  report.line("     DECISION VARIABLES (X-VECTOR)");
  report.numbered(std::span<const double>(x.data(), n));
  if (ncon != 0) {
    report.line();
    report.line("     CONSTRAINT VALUES (G-VECTOR)");
    report.numbered(std::span<const double>(g.data(), static_cast<std::size_t>(ncon)));
    report.line();
    report.line("     THERE ARE" + fortran_i(static_cast<long>(final_active.size()), 5) +
                " ACTIVE CONSTRAINTS");
    if (!final_active.empty()) {
      report.line("     CONSTRAINT NUMBERS ARE");
      report.integers(final_active);
    }
    report.line();
    report.line("     THERE ARE" + fortran_i(static_cast<long>(final_violated.size()), 5) +
                " VIOLATED CONSTRAINTS");
    if (!final_violated.empty()) {
      report.line("     CONSTRAINT NUMBERS ARE");
      report.integers(final_violated);
    }
  }
  if (nside != 0) {
    report.line();
    report.line("     THERE ARE" + fortran_i(static_cast<long>(final_side.size()), 5) +
                " ACTIVE SIDE CONSTRAINTS");
    if (!final_side.empty()) {
      report.line("     DECISION VARIABLES AT LOWER OR UPPER BOUNDS (MINUS INDICATES LOWER BOUND)");
      report.integers(final_side);
    }
  }
  report.line();
  report.line("     TERMINATION CRITERION");
  if (iter >= eff.itmax) report.line("          ITER EQUALS ITMAX");
  if (nfeas >= nfeasct)
    report.line("          NFEASCT CONSECUTIVE ITERATIONS FAILED TO PRODUCE A   FEASIBLE DESIGN");
  if (iobj >= eff.itrm)
    report.line("          ABS(1-OBJ(I-1)/OBJ(I)) LESS THAN DELFUN FOR" + fortran_i(eff.itrm, 3) +
                " ITERATIONS");
  if (kobj >= eff.itrm)
    report.line("          ABS(OBJ(I)-OBJ(I-1))   LESS THAN DABFUN FOR" + fortran_i(eff.itrm, 3) +
                " ITERATIONS");
  report.line();
  report.line("     NUMBER OF ITERATIONS =" + fortran_i(iter, 5));
  report.line();
  report.line("     OBJECTIVE FUNCTION WAS EVALUATED        " + fortran_i(ncal[0], 5) + "  TIMES");
  if (ncon > 0) {
    report.line();
    report.line("     CONSTRAINT FUNCTIONS WERE EVALUATED" + fortran_i(ncal[0], 10) + "  TIMES");
  }
  if (eff.nfdg != 0) {
    report.line();
    report.line("     GRADIENT OF OBJECTIVE WAS CALCULATED" + fortran_i(ncal[1], 9) + "  TIMES");
  }
  if (ncon > 0 && eff.nfdg == 1) {
    report.line();
    report.line("     GRADIENTS OF CONSTRAINTS WERE CALCULATED" + fortran_i(ncal[1], 5) +
                "  TIMES");
  }
}

}  // namespace conmin::detail
