// CONMIN control parameters (COMMON /CNMN1/ of the legacy code) with their legacy names, the
// legacy "zero means default" rules, and setting by legacy name.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace conmin {

/// How the legacy code's undecorated literals (.01, -.1, .9 ...) are widened.
/// `single_literals` reproduces the as-written double-precision build (the literals are REAL*4
/// constants widened to double: 0.01 -> 0.0099999997764825820922851562); `double_literals`
/// reproduces the promoted build (-fdefault-real-8: 0.01 is the double 0.01).
enum class Constants { single_literals, double_literals };

/// Every member keeps the legacy name in its comment. A member left at 0 means "use the legacy
/// default" exactly where the legacy code has that rule (see each comment); the effective values
/// are reported by Solver::effective_options() and each substitution by Solver::substitutions().
struct Options {
  int iprint = 0;     ///< IPRINT: 0..5, printed report level (report goes to the caller's stream).
  int itmax = 0;      ///< ITMAX: iteration limit; <= 0 -> 20.
  int icndir = 0;     ///< ICNDIR: conjugate-direction restart interval; == 0 -> NDV+1.
  int nscal = 0;      ///< NSCAL: 0 no scaling; > 0 rescale every NSCAL iterations; < 0 use `scal`.
  int nfdg = 0;       ///< NFDG: 0 all gradients by finite differences; 1 all analytic; 2 analytic
                      ///< objective gradient, constraint gradients by finite differences.
  int linobj = 0;     ///< LINOBJ: non-zero declares the objective linear.
  int itrm = 0;       ///< ITRM: consecutive-iteration count of the convergence tests; <= 0 -> 3.
  double fdch = 0;    ///< FDCH: relative finite-difference step; <= 0 -> 0.01.
  double fdchm = 0;   ///< FDCHM: minimum absolute finite-difference step; <= 0 -> 0.01.
  double ct = 0;      ///< CT: constraint thickness (made negative); 0 -> -0.1.
  double ctmin = 0;   ///< CTMIN: minimum |CT| (non-linear); <= 0 -> 0.004.
  double ctl = 0;     ///< CTL: thickness for linear constraints; 0 -> -0.01.
  double ctlmin = 0;  ///< CTLMIN: minimum |CTL|; <= 0 -> 0.001.
  double theta = 0;   ///< THETA: push-off factor; <= 0 -> 1.0.
  double phi = 0;     ///< PHI: accepted for completeness; the legacy PHI is internal (starts at 5),
                      ///< a user value is ignored exactly as in the legacy code.
  double delfun = 0;  ///< DELFUN: relative objective-change tolerance; <= 0 -> 0.0001.
  double dabfun = 0;  ///< DABFUN: absolute objective-change tolerance; <= 0 -> 0.001*|OBJ0|,
                      ///< then floored at 1e-10.
  double alphax =
      0;  ///< ALPHAX: max fractional change of a variable in the first step; <= 0 -> 0.1.
  double abobj1 = 0;  ///< ABOBJ1: fractional objective change of the first step; <= 0 -> 0.1.
  std::vector<double> scal;  ///< SCAL: user scaling vector, used when NSCAL < 0 (size NDV).
  /// N1..N5: the legacy array dimensions. 0 derives them: N1 = NDV+2, N2 = NCON+2*NDV,
  /// N3 = NCON+2*NDV+1 (never exhausted), N4 = max(N3, NDV), N5 = 2*N4. Only N3 changes the
  /// algorithm (termination when NAC >= N3); all five are printed in the IPRINT >= 2 heading.
  int n1 = 0, n2 = 0, n3 = 0, n4 = 0, n5 = 0;
  Constants constants = Constants::single_literals;  ///< "constants": legacy | double
};

/// Sets one option by its legacy name ("DELFUN", "ITMAX", ..., case-insensitive) or by
/// "CONSTANTS" (value 0 = legacy single literals, 1 = double). Integer options must get an
/// integral value. Throws std::invalid_argument naming the option when the name is unknown or the
/// value does not fit (non-finite, or not an integer for an integer option).
void set_by_name(Options& options, std::string_view name, double value);

/// The ranges of the controls that a run checks when it starts, whatever the problem: IPRINT in
/// 0..5, NFDG in 0..2. Throws std::invalid_argument naming the control.
void check_controls(const Options& options);

/// Sets "constants" from its text form: "legacy"/"single" or "double". Throws
/// std::invalid_argument naming the option for anything else.
void set_constants_by_name(Options& options, std::string_view value);

/// Reads one option by legacy name (throws std::invalid_argument for an unknown name).
double get_by_name(const Options& options, std::string_view name);

/// The legacy names accepted by set_by_name, in COMMON /CNMN1/ order.
const std::vector<std::string>& option_names();

/// One legacy default substituted for a user value (the legacy code does this silently; the port
/// does the same and lists it).
struct Substitution {
  std::string name;  ///< legacy name, e.g. "DELFUN"
  double given = 0;  ///< value the caller passed
  double used = 0;   ///< value the algorithm used
  std::string rule;  ///< the legacy rule, e.g. "DELFUN <= 0 -> 0.0001"
};

}  // namespace conmin
