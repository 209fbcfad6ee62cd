// Fortran-style number formatting for the legacy report (gfortran's Ew.d and Iw output).
#include "report.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <string>

namespace conmin::detail {

namespace {

std::string right(const std::string& s, int w) {
  if (static_cast<int>(s.size()) > w) return std::string(static_cast<std::size_t>(w), '*');
  return std::string(static_cast<std::size_t>(w) - s.size(), ' ') + s;
}

}  // namespace

std::string fortran_e(double v, int w, int d) {
  if (std::isnan(v)) return right("NaN", w);
  if (std::isinf(v)) return right(v < 0 ? "-Infinity" : "Infinity", w);
  // The digits d1.d2...dd and exponent e of v = d1.d2..dd x 10^e, correctly rounded as gfortran
  // does; Fortran prints 0.d1d2...dd x 10^(e+1).
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", d - 1, std::fabs(v));
  std::string text(buf);
  const auto epos = text.find('e');
  std::string digits;
  for (std::size_t i = 0; i < epos; ++i)
    if (text[i] != '.') digits += text[i];
  int exponent = std::atoi(text.c_str() + epos + 1) + 1;
  if (v == 0.0) exponent = 0;
  std::string exp_text;
  const int ae = std::abs(exponent);
  char ebuf[16];
  if (ae <= 99) {
    std::snprintf(ebuf, sizeof ebuf, "E%c%02d", exponent < 0 ? '-' : '+', ae);
  } else {
    std::snprintf(ebuf, sizeof ebuf, "%c%03d", exponent < 0 ? '-' : '+', ae);
  }
  exp_text = ebuf;
  const bool negative = std::signbit(v) && v != 0.0;
  std::string body = "." + digits + exp_text;
  std::string with_zero = (negative ? "-0" : "0") + body;
  if (static_cast<int>(with_zero.size()) <= w) return right(with_zero, w);
  return right((negative ? "-" : "") + body, w);
}

std::string fortran_i(long v, int w) { return right(std::to_string(v), w); }

void Report::line(const std::string& text) {
  if (out_) *out_ << text << '\n';
}

void Report::blank_lines(int n) {
  for (int i = 0; i < n; ++i) line();
}

void Report::numbered(std::span<const double> v, int per_line, int w, int d) {
  for (std::size_t i = 0; i < v.size(); i += static_cast<std::size_t>(per_line)) {
    std::string text = "   " + fortran_i(static_cast<long>(i + 1), 5) + ")  ";
    for (std::size_t j = i; j < v.size() && j < i + static_cast<std::size_t>(per_line); ++j)
      text += fortran_e(v[j], w, d);
    line(text);
  }
}

void Report::values(std::span<const double> v, int lead, int per_line, int w, int d) {
  const std::string pad(static_cast<std::size_t>(lead), ' ');
  std::string text = pad;
  int count = 0;
  for (double value : v) {
    if (count == per_line) {
      line(text);
      text = pad;
      count = 0;
    }
    text += fortran_e(value, w, d);
    ++count;
  }
  line(text);
}

void Report::integers(std::span<const int> v, int lead, int per_line, int w) {
  const std::string pad(static_cast<std::size_t>(lead), ' ');
  std::string text = pad;
  int count = 0;
  for (int value : v) {
    if (count == per_line) {
      line(text);
      text = pad;
      count = 0;
    }
    text += fortran_i(value, w);
    ++count;
  }
  line(text);
}

}  // namespace conmin::detail
