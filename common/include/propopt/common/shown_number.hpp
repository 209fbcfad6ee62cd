// A number as an error message shows it: 6 significant digits ("1e+300"), never the hundreds of
// digits std::to_string gives a huge double. Shared by fem and bem, which otherwise share no code.
#pragma once

#include <cstdio>
#include <string>

namespace propopt_common {

inline std::string shown_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace propopt_common
