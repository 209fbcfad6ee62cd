// A line of a CONMIN printout split into its words and its numbers, with the precision each
// number was printed with. Fortran writes E fields side by side without a blank when a value is
// negative ("-0.10000E+01-0.60000E+01") and drops the E of a three-digit exponent
// ("0.12345-100"); both are read here. Internal header of conmin_diff.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <conmin_diff/conmin_diff.hpp>

namespace conmin_diff::detail {

struct PrintedNumber {
  double value = 0;
  bool integer = false;  ///< no decimal point and no exponent (counts, numbers, labels)
  double unit = 0;       ///< one unit of the last printed digit (0 for integers)
  std::string text;      ///< as printed
  std::size_t fraction_digits = 0;  ///< digits after the decimal point
  bool exponent = false;            ///< printed with an exponent (E, D or a three-digit one)
};

/// Printed in the same layout (integer or not, as many decimals, both with or both without an
/// exponent). CONMIN prints each quantity in one FORMAT, so a number in another layout ("0."
/// where the other file has 0.38369E-13) is a cut or damaged line, whatever its value.
bool same_layout(const PrintedNumber& a, const PrintedNumber& b);

struct SplitLine {
  /// The words and punctuation with every number replaced by '#' and blanks removed: two lines
  /// with the same skeleton have the same layout whatever their values.
  std::string skeleton;
  std::vector<PrintedNumber> numbers;
  /// text_before[k]: the words between number k-1 (or the line start) and number k;
  /// text_after: the words after the last number.
  std::vector<std::string> text_before;
  std::string text_after;
};

SplitLine split_line(std::string_view line);

/// Judges one pair of numbers and updates the counts of `c`; returns true when they differ
/// beyond tolerance (and beyond round-off when `last_digit_is_roundoff`).
bool numbers_differ(const PrintedNumber& a, const PrintedNumber& b, const Tolerance& tol,
                    bool last_digit_is_roundoff, Comparison& c);

/// Records d as the first divergence unless one is already recorded.
void note_divergence(Comparison& c, Divergence d);

/// Trims blanks (and the characters in `extra`) from both ends.
std::string trim(std::string_view s, std::string_view extra = "");

/// Calls visit(number, line) for every line of `text` that is not blank, with its 1-based line
/// number (blank lines count) and without the line end ("\n" or "\r\n").
template <class Visit>
void for_each_nonblank_line(std::string_view text, Visit&& visit) {
  int number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string line(text.substr(pos, end - pos));
    pos = end + 1;
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!trim(line).empty()) visit(number, std::move(line));
  }
}

}  // namespace conmin_diff::detail
