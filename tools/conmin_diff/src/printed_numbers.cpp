// Splitting a printout line into words and numbers, and the tolerance test on a pair of numbers.
#include "printed_numbers.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace conmin_diff::detail {

namespace {

/// The largest exponent magnitude read: doubles end at 1e308, a printed mantissa would need
/// this many digits to bring a larger exponent back into range.
constexpr long kExponentLimit = 1'000'000'000;

bool is_digit(char ch) { return std::isdigit(static_cast<unsigned char>(ch)) != 0; }
bool is_alpha(char ch) { return std::isalpha(static_cast<unsigned char>(ch)) != 0; }

/// Does a number start at s[i] (an optional sign, then a digit or ".digit")?
bool number_starts(std::string_view s, std::size_t i) {
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  if (i < s.size() && is_digit(s[i])) return true;
  return i + 1 < s.size() && s[i] == '.' && is_digit(s[i + 1]);
}

std::size_t count_digits(std::string_view s, std::size_t i) {
  std::size_t n = 0;
  while (i + n < s.size() && is_digit(s[i + n])) ++n;
  return n;
}

/// Reads the number at s[i], advancing i past it.
PrintedNumber read_number(std::string_view s, std::size_t& i) {
  const std::size_t start = i;
  if (s[i] == '+' || s[i] == '-') ++i;
  i += count_digits(s, i);
  std::size_t fraction_digits = 0;
  bool has_point = false, has_exponent = false;
  std::size_t mantissa_end = i;
  long exponent = 0;
  if (i < s.size() && s[i] == '.') {
    has_point = true;
    ++i;
    fraction_digits = count_digits(s, i);
    i += fraction_digits;
    mantissa_end = i;
    const bool letter = i < s.size() && (s[i] == 'E' || s[i] == 'e' || s[i] == 'D' || s[i] == 'd');
    std::size_t sign_at = letter ? i + 1 : i;
    const bool signed_exponent = sign_at < s.size() && (s[sign_at] == '+' || s[sign_at] == '-');
    const std::size_t digits_at = signed_exponent ? sign_at + 1 : sign_at;
    const std::size_t n = count_digits(s, digits_at);
    // "E+01", "E-5", or (Ew.d with |exponent| > 99) a sign and exactly three digits "-100".
    const bool three_digit = !letter && signed_exponent && n == 3 &&
                             !(digits_at + n < s.size() && s[digits_at + n] == '.');
    if ((letter && n > 0) || three_digit) {
      has_exponent = true;
      // strtol saturates a run of digits too long for a long; the clamp keeps the arithmetic
      // on the exponent below in range (and changes no value: strtod's result is 0 or
      // infinite long before).
      const std::string digits(s.substr(sign_at, digits_at + n - sign_at));
      exponent = std::clamp(std::strtol(digits.c_str(), nullptr, 10), -kExponentLimit, kExponentLimit);
      i = digits_at + n;
    }
  }
  PrintedNumber p;
  p.text = std::string(s.substr(start, i - start));
  p.integer = !has_point && !has_exponent;
  p.fraction_digits = fraction_digits;
  p.exponent = has_exponent;
  const std::string mantissa(s.substr(start, mantissa_end - start));
  // Correctly rounded decimal -> double (strtod), as the printed text says.
  p.value = std::strtod((mantissa + "e" + std::to_string(exponent)).c_str(), nullptr);
  p.unit = p.integer ? 0.0
                     : std::pow(10.0, static_cast<double>(exponent) - static_cast<double>(fraction_digits));
  return p;
}

}  // namespace

std::string trim(std::string_view s, std::string_view extra) {
  auto strip = [&](char ch) {
    return std::isspace(static_cast<unsigned char>(ch)) != 0 || extra.find(ch) != std::string_view::npos;
  };
  std::size_t b = 0, e = s.size();
  while (b < e && strip(s[b])) ++b;
  while (e > b && strip(s[e - 1])) --e;
  return std::string(s.substr(b, e - b));
}

SplitLine split_line(std::string_view s) {
  SplitLine out;
  std::string words;  // the text since the last number
  std::size_t i = 0;
  while (i < s.size()) {
    const char ch = s[i];
    if (is_alpha(ch)) {
      // A word, digits included (N1, CNMN01): never a number.
      const std::size_t b = i;
      while (i < s.size() && (is_alpha(s[i]) || is_digit(s[i]) || s[i] == '_')) ++i;
      out.skeleton.append(s.substr(b, i - b));
      words.append(s.substr(b, i - b));
      continue;
    }
    if (number_starts(s, i)) {
      out.numbers.push_back(read_number(s, i));
      out.skeleton.push_back('#');
      out.text_before.push_back(trim(words));
      words.clear();
      continue;
    }
    if (!std::isspace(static_cast<unsigned char>(ch))) out.skeleton.push_back(ch);
    words.push_back(ch);
    ++i;
  }
  out.text_after = trim(words);
  return out;
}

bool same_layout(const PrintedNumber& a, const PrintedNumber& b) {
  return a.integer == b.integer && a.fraction_digits == b.fraction_digits && a.exponent == b.exponent;
}

bool numbers_differ(const PrintedNumber& a, const PrintedNumber& b, const Tolerance& tol,
                    bool last_digit_is_roundoff, Comparison& c) {
  ++c.numbers_compared;
  if (std::isnan(a.value) || std::isnan(b.value)) {
    const bool differ = std::isnan(a.value) != std::isnan(b.value);
    if (differ) ++c.numbers_differ;
    return differ;
  }
  if (a.value == b.value) return false;  // also equal infinities
  const double diff = std::abs(a.value - b.value);
  if (std::isfinite(diff)) c.max_abs_difference = std::max(c.max_abs_difference, diff);
  if (a.integer && b.integer) {
    ++c.numbers_differ;
    return true;
  }
  if (diff <= tol.atol + tol.rtol * std::max(std::abs(a.value), std::abs(b.value))) return false;
  // One unit of the last printed digit (the coarser of the two), with a margin for the decimal
  // to binary conversion of the printed texts.
  if (last_digit_is_roundoff && diff <= std::max(a.unit, b.unit) * (1 + 1e-9)) {
    ++c.numbers_roundoff;
    return false;
  }
  ++c.numbers_differ;
  return true;
}

void note_divergence(Comparison& c, Divergence d) {
  if (!c.first) c.first = std::move(d);
}

}  // namespace conmin_diff::detail
