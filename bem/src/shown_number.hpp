// A number as bem's error messages show it: 6 significant digits ("1e+300"), never the hundreds
// of digits std::to_string gives a huge double.
#pragma once

#include <cstdio>
#include <string>

namespace bem::detail {

inline std::string shown(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace bem::detail
