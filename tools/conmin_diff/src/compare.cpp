// Which kind of file an input is, the comparison of two inputs of the same kind, and the report.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "printed_numbers.hpp"

namespace conmin_diff {

InputKind detect_kind(std::string_view text, const std::string& name) {
  const std::string first = detail::trim(text.substr(0, text.find('\n')));
  if (first.rfind("call,kind,", 0) == 0) return InputKind::trace;
  // Every printout at IPRINT >= 1 starts with the banner; the final information, the LINOBJ
  // and bound messages are the other texts CONMIN writes.
  // A printout whose banner was deleted still has its other blocks.
  for (const char* mark : {"C O N M I N", "FINAL OPTIMIZATION INFORMATION", "* * CONMIN DETECTS",
                           "CONTROL RETURNED TO CALLING PROGRAM", "INITIAL FUNCTION INFORMATION",
                           "BEGIN ITERATION NUMBER", "CONTROL PARAMETERS"})
    if (text.find(mark) != std::string_view::npos) return InputKind::printout;
  throw InputError(name + " is neither a CONMIN printout (no banner \"C O N M I N\" and no final "
                          "information) nor a call trace (first line \"call,kind,...\")");
}

void check_tolerance(const Tolerance& tol) {
  for (const auto& [name, value] : {std::pair{"--rtol", tol.rtol}, std::pair{"--atol", tol.atol}})
    if (!std::isfinite(value) || value < 0) {
      char text[40];
      std::snprintf(text, sizeof text, "%g", value);
      throw InputError(std::string(name) + " must be a finite number >= 0, got " + text);
    }
}

Comparison compare(std::string_view a, std::string_view b, const Tolerance& tol,
                   const PrintoutOptions& options) {
  const InputKind ka = detect_kind(a, "A");
  const InputKind kb = detect_kind(b, "B");
  if (ka != kb)
    throw InputError(std::string("A is a ") + (ka == InputKind::trace ? "trace" : "printout") +
                     " and B is a " + (kb == InputKind::trace ? "trace" : "printout") +
                     ": compare two of the same kind");
  return ka == InputKind::trace ? compare_traces(a, b, tol) : compare_printouts(a, b, tol, options);
}

namespace {

const char* const kMissing = "(missing)";

/// " (line 12 of A, line 14 of B)", or where the input that has no such line would have it.
std::string lines_text(const Divergence& d) {
  if (d.line_a <= 0 && d.line_b <= 0) return "";
  auto side = [](const char* name, int line, bool missing) {
    if (!missing) return "line " + std::to_string(line) + " of " + name;
    return std::string("none in ") + name + (line > 0 ? " (near its line " + std::to_string(line) + ")" : "");
  };
  return " (" + side("A", d.line_a, d.a == kMissing) + ", " + side("B", d.line_b, d.b == kMissing) + ")";
}

/// "A: 3 lines from line 1, B: none; compared" for the driver's lines and the verdict.
std::string counts_text(const LineCount& a, const LineCount& b) {
  auto one = [](const char* name, const LineCount& n) {
    return std::string(name) + ": " +
           (n.count == 0 ? std::string("none")
                         : std::to_string(n.count) + " from line " + std::to_string(n.first_line));
  };
  return one("A", a) + ", " + one("B", b);
}

}  // namespace

std::string describe(const Comparison& c) {
  std::ostringstream out;
  char max_diff[32];
  std::snprintf(max_diff, sizeof max_diff, "%.3g", c.max_abs_difference);
  if (c.first) {
    const Divergence& d = *c.first;
    out << "first divergence: " << d.where << ": " << d.quantity << ": A " << d.a << ", B " << d.b
        << lines_text(d) << '\n';
  } else {
    out << "same within tolerance\n";
  }
  if (!c.truncated.empty()) out << c.truncated << '\n';
  out << "numbers compared: " << c.numbers_compared << ", differ: " << c.numbers_differ;
  if (c.kind == InputKind::printout)
    out << ", within one unit of the last printed digit: " << c.numbers_roundoff;
  out << ", largest absolute difference: " << max_diff << '\n';
  out << (c.kind == InputKind::printout ? "lines" : "fields or rows")
      << " with different text: " << c.text_differ << '\n';
  if (c.kind != InputKind::printout) return out.str();
  if (c.driver_a.count + c.driver_b.count > 0)
    out << "driver lines (not CONMIN's): " << counts_text(c.driver_a, c.driver_b)
        << (c.driver_lines_compared ? "; compared in order (--ignore-driver-lines leaves them out)"
                                    : "; left out (--ignore-driver-lines)")
        << '\n';
  if (c.verdict_a.count + c.verdict_b.count > 0)
    out << "propopt's VERDICT block: " << counts_text(c.verdict_a, c.verdict_b)
        << (c.verdict_compared ? "; compared (--compare-verdict)"
                               : "; left out of the comparison (--compare-verdict compares it)")
        << '\n';
  return out.str();
}

}  // namespace conmin_diff
