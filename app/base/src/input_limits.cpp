// Size limits of the input (input_limits.hpp) and their messages.
#include "propopt/base/input_limits.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "propopt/base/errors.hpp"
#include "propopt/common/number_text.hpp"

namespace propopt::limits {

double conmin_work_bytes(double ndv, double ncon, const ConminDimensions& given) {
  const double n1 = given.n1 > 0 ? given.n1 : ndv + 2;
  const double n2 = given.n2 > 0 ? given.n2 : ncon + 2 * ndv;
  const double n3 = given.n3 > 0 ? given.n3 : ncon + 2 * ndv + 1;
  const double n4 = given.n4 > 0 ? given.n4 : std::max(n3, ndv);
  const double n5 = given.n5 > 0 ? given.n5 : 2 * n4;
  const double active = std::min(n3, ncon + ndv) + 1;
  const double doubles = (ndv + 2) * (n3 + 1) + active * active + 3 * n2 + 6 * ndv + n1 + std::max(n4, n3 + 1);
  const double ints = n2 + (n3 + 1) + std::max(n5, 2 * (n3 + 1)) + n3 + 1;
  return 8 * doubles + 4 * ints;
}

namespace {
double band_equations(double span, double chord) { return 5.0 * (2.0 * span + 1.0) * (2.0 * chord + 1.0); }
double half_bandwidth(double chord) { return 5.0 * (2.0 * (2.0 * chord + 1.0) + 3.0) - 1.0; }
}  // namespace

double band_matrix_bytes(double span, double chord) { return 8.0 * band_equations(span, chord) * (half_bandwidth(chord) + 1.0); }
double band_factor_flops(double span, double chord) {
  return band_equations(span, chord) * half_bandwidth(chord) * half_bandwidth(chord);
}

double plate_modes_bytes(double span, double chord, double modes) {
  const double n = band_equations(span, chord);
  const double ncv = std::min(n, std::max(2 * modes + 1, modes + 20));
  return 8.0 * (n * ncv + 2 * ncv * ncv);
}

double blade_analysis_bytes(double span, double chord) {
  return 2.0 * band_matrix_bytes(span, chord) + kBladeBytesPerElement * span * chord;
}

double conmin_record_bytes(double ndv, double ncon, double itmax) {
  return itmax * (kRecordBytesPerIteration + kRecordBytesPerValue * (ndv + ncon));
}

std::string bytes_text(double bytes) {
  const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) bytes /= 1000.0, ++u;
  using propopt_common::formatted;
  return formatted(bytes, u == 0 ? propopt_common::decimals(0) : propopt_common::significant(3)) + " " + units[u];
}

std::pair<std::string, std::string> bytes_texts(double bytes, double limit) {
  std::pair<std::string, std::string> texts{bytes_text(bytes), bytes_text(limit)};
  if (texts.first != texts.second) return texts;
  const auto exact = [](double v) { return propopt_common::formatted(v, propopt_common::decimals(0)) + " bytes"; };
  return {exact(bytes), exact(limit)};
}

void check_work_bytes(double bytes, const std::string& what, bool allow_large, double flops, const std::string& remedy) {
  const auto limit = static_cast<double>(kMaxWorkBytes);
  if (!(bytes > limit)) return;
  const auto [needed, allowed] = bytes_texts(bytes, limit);
  if (!allow_large)
    throw InputError(what + " would need " + needed + " of memory (limit " + allowed + "; " + remedy + ")");
  std::cerr << "propopt: --allow-large: " << what << " needs about " << bytes_text(bytes) << " of memory";
  if (flops > 0) {
    std::cerr << " and roughly " << propopt_common::formatted(flops / kRoughFlopsPerSecond, propopt_common::significant(2))
              << " s";
  }
  std::cerr << '\n';
}

}  // namespace propopt::limits
