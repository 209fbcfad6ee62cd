// Size limits of the input (input_limits.hpp) and their messages.
#include "input_limits.hpp"

#include <cstdio>
#include <iostream>

#include "errors.hpp"

namespace propopt::limits {

std::string bytes_text(double bytes) {
  const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) bytes /= 1000.0, ++u;
  char buf[48];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.3g %s", bytes, units[u]);
  return buf;
}

void check_work_bytes(double bytes, const std::string& what, bool allow_large, double flops) {
  const auto limit = static_cast<double>(kMaxWorkBytes);
  if (!(bytes > limit)) return;
  if (!allow_large)
    throw InputError(what + " would need " + bytes_text(bytes) + " of memory (limit " + bytes_text(limit) +
                     "; --allow-large runs it anyway)");
  std::cerr << "propopt: --allow-large: " << what << " needs about " << bytes_text(bytes) << " of memory";
  if (flops > 0) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2g", flops / kRoughFlopsPerSecond);
    std::cerr << " and roughly " << buf << " s";
  }
  std::cerr << '\n';
}

}  // namespace propopt::limits
