// Every way propopt writes a double as text, in one place. Each output has one format and keeps it
// byte for byte (the snapshots and the legacy printouts compare bytes), so the formats are named by
// what they are for; a new output picks one of them instead of a printf format of its own.
//
//   shown_number(v)                    messages and labels: 6 significant digits ("1e+300")
//   round_trip_number(v)               reads back as the same double: 17 significant digits
//   formatted(v, decimals(2))          any printf-like format: significant(n), decimals(n),
//                                      signed_significant(n), signed_decimals(n)
//   report_number(v), csv_number(v), plot_number(v)
//                                      a format plus the text of a value that is not finite
//
// C++ streams write a double with precision p like printf's "%.pg" (libstdc++ formats it with that
// very conversion), so `significant(p)` is also the format of `out.precision(p); out << v;`: the
// tables written through a stream set it once (sweep.csv 8 digits, the bem sweep's CSVs 10).
// fem and bem use this header too (they link nothing of each other or of app/).
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

namespace propopt_common {

// How a number is written: `precision` significant digits (printf's %g) or `precision` digits
// after the decimal point (%f), with a '+' on positive values where a change is shown.
struct NumberFormat {
  enum class Notation { significant, fixed };
  Notation notation = Notation::significant;
  int precision = 6;
  bool plus_sign = false;
};

// "%.ng": the shortest of plain and exponent notation, trailing zeros dropped.
constexpr NumberFormat significant(int n) { return {NumberFormat::Notation::significant, n, false}; }
// "%.nf": a fixed number of decimals, for table columns of one quantity.
constexpr NumberFormat decimals(int n) { return {NumberFormat::Notation::fixed, n, false}; }
// "%+.ng" and "%+.nf": a change or a direction, signed either way.
constexpr NumberFormat signed_significant(int n) { return {NumberFormat::Notation::significant, n, true}; }
constexpr NumberFormat signed_decimals(int n) { return {NumberFormat::Notation::fixed, n, true}; }

// `v` in format `f`, as printf writes it (a value that is not finite as "nan", "-inf", ...).
inline std::string formatted(double v, NumberFormat f) {
  const bool fixed = f.notation == NumberFormat::Notation::fixed;
  const char* format = fixed ? (f.plus_sign ? "%+.*f" : "%.*f") : (f.plus_sign ? "%+.*g" : "%.*g");
  // Measured first, then written whole: never a cut number, whatever the value and precision.
  const int n = std::snprintf(nullptr, 0, format, f.precision, v);
  if (n <= 0) return {};
  std::string out(static_cast<std::size_t>(n), '\0');
  std::snprintf(out.data(), out.size() + 1, format, f.precision, v);
  return out;
}

// `v` in format `f`, or `missing` when v is NaN or infinite (an output's word for "no value").
inline std::string formatted_or(double v, NumberFormat f, std::string_view missing) {
  return std::isfinite(v) ? formatted(v, f) : std::string(missing);
}

// A number as a message or a label shows it: 6 significant digits (an ostream's default), never
// the hundreds of digits std::to_string gives a huge double. Error messages of fem, bem and app,
// setting values in file names and labels.
inline std::string shown_number(double v) { return formatted(v, significant(6)); }

// A number that reads back as the same double (17 significant digits): result files, the traces'
// comparisons, error messages that quote an exact bound of a problem file.
inline std::string round_trip_number(double v) { return formatted(v, significant(17)); }

// A cell of a Markdown report (report.md): 4 significant digits unless the column says otherwise;
// "n/a" for a quantity that is not defined.
inline std::string report_number(double v, NumberFormat f = significant(4)) { return formatted_or(v, f, "n/a"); }

// A field of a CSV table: 10 significant digits unless told; an empty field for no value.
inline std::string csv_number(double v, NumberFormat f = significant(10)) { return formatted_or(v, f, ""); }

// A number of a gnuplot data file or script: 10 significant digits unless told; "NaN" for no
// value, which gnuplot reads as a missing point.
inline std::string plot_number(double v, NumberFormat f = significant(10)) { return formatted_or(v, f, "NaN"); }

}  // namespace propopt_common
