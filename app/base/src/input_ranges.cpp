// The allowed input ranges (input_ranges.hpp) and their messages.
#include "propopt/base/input_ranges.hpp"

#include <cmath>

#include "propopt/base/errors.hpp"
#include "propopt/common/number_text.hpp"

namespace propopt {
// The format of fem's and bem's messages too.
std::string number_text(double v) { return propopt_common::shown_number(v); }

std::string precise_number_text(double v) { return propopt_common::formatted(v, propopt_common::significant(10)); }

bool InputRange::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above_lo = lo_open ? v > lo : v >= lo;
  const bool below_hi = hi_open ? v < hi : v <= hi;
  return above_lo && below_hi;
}

std::string InputRange::text() const {
  return (lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) + (hi_open ? ")" : "]");
}

void check_range(const InputRange& range, double v, const std::string& what) {
  if (!range.contains(v)) throw InputError(what + " must be in " + range.text() + " (got " + number_text(v) + ")");
}

std::string CountRange::text() const { return "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]"; }

void check_count(const CountRange& range, long long v, const std::string& what) {
  if (!range.contains(v)) throw InputError(what + " must be in " + range.text() + " (got " + std::to_string(v) + ")");
}

}  // namespace propopt
