// conmin_diff: compares two CONMIN printouts (the legacy report at any IPRINT level) or two call
// traces (reference calls.csv / propopt trace.csv), aligned by iteration and call, with a relative
// and an absolute tolerance; in printouts a difference of one unit in the last printed digit is
// round-off. Used by `propopt conmin-diff`; depends on nothing else of propopt.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <optional>
#include <string>
#include <string_view>

namespace conmin_diff {

struct Tolerance {
  double rtol = 1e-10;  ///< relative: |a-b| <= atol + rtol*max(|a|,|b|)
  double atol = 1e-12;  ///< absolute, for near-zero constraint values
};

/// What a printout comparison looks at besides CONMIN's own lines.
struct PrintoutOptions {
  /// Lines a driver wrote between CONMIN's (no format CONMIN writes): compared in order (the
  /// default) or left out and only counted.
  bool ignore_driver_lines = false;
  /// propopt's VERDICT block (report.txt of `propopt conmin`): left out and counted (the default,
  /// so that a legacy printout and propopt's report of the same run are the same) or compared.
  bool compare_verdict = false;
};

/// Lines of one kind in a printout: how many and where the first one is (1-based, 0 if none).
struct LineCount {
  std::size_t count = 0;
  int first_line = 0;
};

enum class InputKind { printout, trace };

/// The first place where the two inputs differ beyond tolerance.
struct Divergence {
  std::string where;     ///< "iteration 4" / "call 57 (iteration 4, obj)" / "final information"
  std::string quantity;  ///< "OBJ", "X(3)", "G(2)", "ALPHA", "active constraints", "text", ...
  std::string a, b;      ///< both values as printed ("(missing)" when one side has none)
  int line_a = 0, line_b = 0;  ///< 1-based line numbers (0 when not applicable)
};

struct Comparison {
  InputKind kind = InputKind::printout;
  std::size_t numbers_compared = 0;
  std::size_t numbers_differ = 0;    ///< beyond tolerance and beyond round-off
  std::size_t numbers_roundoff = 0;  ///< beyond rtol/atol but within one unit of the last digit
  std::size_t text_differ = 0;       ///< lines (or rows/fields) whose words or layout differ
  double max_abs_difference = 0;     ///< over the numbers compared
  std::optional<Divergence> first;
  /// Printouts: the driver's lines and propopt's VERDICT block of each input, and whether they
  /// were compared (PrintoutOptions).
  LineCount driver_a, driver_b, verdict_a, verdict_b;
  bool driver_lines_compared = true, verdict_compared = false;
  /// Printouts: "B is truncated at line 812 (A goes on at line 813: ...)" when one input ends where
  /// the other goes on; empty otherwise.
  std::string truncated;
  bool same() const { return numbers_differ == 0 && text_differ == 0; }
};

/// Bad input (not a printout or a trace, kinds that do not match, a malformed row, a tolerance
/// that is negative or not finite): the message
/// names the input and the line.
struct InputError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Throws InputError unless rtol and atol are finite and >= 0.
void check_tolerance(const Tolerance& tol);

/// Which kind of file `text` is; throws InputError naming `name` when it is neither.
InputKind detect_kind(std::string_view text, const std::string& name);

/// Compares two printouts (A and B name the inputs in messages): their blocks (banner, heading,
/// initial information, each iteration, final information) matched in order, so that a file
/// with several runs or repeated iteration numbers is the same as itself.
Comparison compare_printouts(std::string_view a, std::string_view b, const Tolerance& tol,
                             const PrintoutOptions& options = {});
/// Compares two call traces row by row (call number, kind, infog, iter exactly; numbers with tol).
Comparison compare_traces(std::string_view a, std::string_view b, const Tolerance& tol);
/// Detects the kinds and compares; throws InputError when they differ or are unrecognised.
Comparison compare(std::string_view a, std::string_view b, const Tolerance& tol,
                   const PrintoutOptions& options = {});

/// The report: first divergence (or "same within tolerance") and the counts, one item a line.
std::string describe(const Comparison& c);

}  // namespace conmin_diff
