// A CONMIN printout read into blocks: the lines before the first banner, the banner, the
// heading (control parameters), the initial information, each iteration, the final information
// and propopt's VERDICT block, in the order they are printed (a file may hold several runs).
// Each line is CONMIN's (a layout CONMIN prints), the driver's (any other line) or propopt's
// verdict. Internal header of conmin_diff.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "printed_numbers.hpp"

namespace conmin_diff::detail {

struct Line {
  int number = 0;  // 1-based in the file
  std::string text;
  SplitLine split;
  std::vector<std::string> names;  // one per number (empty for the driver's lines)
};

struct Block {
  std::string key;    // what is matched between the files: "iteration 4", "banner", ...
  std::string where;  // for the report: the key, with the run when the file has several
  bool verdict = false;
  int first_line = 0;
  int run = 0;  // 1-based; 0 before the first banner
  std::vector<Line> lines;   // CONMIN's lines (or the verdict's)
  std::vector<Line> driver;  // the driver's lines inside the block
};

struct Printout {
  std::vector<Block> blocks;
  int last_line = 0;  // the last non-blank line
  LineCount driver, verdict;
};

Printout read_printout(std::string_view text);

/// A row of numbers only ("   1)   0.1E+01 -0.2E+01", "    1    3").
bool numeric_row(const SplitLine& line);
/// Is this a line CONMIN writes (one of its FORMATs, a row of numbers, the banner)?
bool written_by_conmin(const SplitLine& line, std::string_view text);
/// A line of the banner box, or any line with "C O N M I N".
bool banner_line(const SplitLine& line, std::string_view text);
/// The first line of propopt's VERDICT block (tools/conmin_lab/src/verdict.cpp).
bool verdict_heading(std::string_view trimmed);

/// Names the numbers of every CONMIN line from the context the lines above set (the vector
/// heading above it and its 1-based index, the words before "=", the column header above a row
/// of controls) so that a divergence reads "iteration 4: X(3)".
class Namer {
 public:
  void name(Line& line);

 private:
  void name_row(Line& line);

  std::string heading_;
  std::string set_context_ = "active constraints";
  std::vector<std::string> header_words_;
  long long index_ = 0;  // the last value's index; counting on cannot overflow
};

}  // namespace conmin_diff::detail
