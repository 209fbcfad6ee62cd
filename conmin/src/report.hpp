// The legacy printed report: Fortran edit descriptors (Ew.d, Iw) as gfortran writes them, and the
// few record layouts CONMIN's FORMAT statements use. Internal header of the conmin library.
#pragma once

#include <iosfwd>
#include <span>
#include <string>

namespace conmin::detail {

/// Fortran Ew.d as gfortran prints it: "0.ddddE+ee" right-justified in w columns (the leading
/// zero is dropped when it does not fit, "+eee" without the E for |exponent| > 99).
std::string fortran_e(double v, int w, int d);
/// Fortran Iw (asterisks when it does not fit).
std::string fortran_i(long v, int w);

class Report {
 public:
  Report(std::ostream* out, int iprint) : out_(out), iprint_(out ? iprint : 0) {}
  /// True when the report is at least at this IPRINT level.
  bool at(int level) const { return out_ != nullptr && iprint_ >= level; }
  /// Messages the legacy code prints whatever IPRINT is (still need a stream).
  bool always() const { return out_ != nullptr; }
  int iprint() const { return iprint_; }

  void line(const std::string& text = {});
  void blank_lines(int n);
  /// FORMAT (3X,I5,1H),2X,6E13.5) for values[first-1 .. ] in groups of six, labelled by the
  /// 1-based index of the first value of each line (the legacy DO ...,6 loops).
  void numbered(std::span<const double> values, int per_line = 6, int w = 13, int d = 5);
  /// A plain repeated edit descriptor: `lead` spaces, then values in Ew.d, `per_line` a record.
  void values(std::span<const double> values, int lead, int per_line, int w, int d);
  /// FORMAT (5X,15I5).
  void integers(std::span<const int> values, int lead = 5, int per_line = 15, int w = 5);

 private:
  std::ostream* out_;
  int iprint_;
};

}  // namespace conmin::detail
