// Printout comparison: the blocks of the two files (printout_blocks.hpp) are matched in order,
// by what they are ("iteration 4", "final information"), skipping on the side that needs the
// fewer skips when they part, so that a file with several runs or repeated iteration numbers
// is the same as itself. Inside a pair of blocks CONMIN's lines are compared in order, and the
// driver's lines in order apart from them (or only counted, PrintoutOptions::ignore_driver_lines).
#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "printout_blocks.hpp"

namespace conmin_diff {

namespace {

using detail::Block;
using detail::Line;
using detail::PrintedNumber;
using detail::Printout;

const std::string kMissing = "(missing)";

std::string quoted(const Line& l) { return "\"" + detail::trim(l.text) + "\""; }

class PrintoutComparison {
 public:
  PrintoutComparison(const Printout& a, const Printout& b, const Tolerance& tol,
                     const PrintoutOptions& options, Comparison& c)
      : a_(a), b_(b), tol_(tol), options_(options), c_(c) {}

  void run() {
    const auto a = compared_blocks(a_);
    const auto b = compared_blocks(b_);
    const auto a_at = positions(a), b_at = positions(b);
    std::size_t i = 0, j = 0;
    while (i < a.size() || j < b.size()) {
      if (i == a.size()) {
        block_in_one(*b[j++], false, 0, true);
      } else if (j == b.size()) {
        block_in_one(*a[i++], true, 0, true);
      } else if (a[i]->key == b[j]->key) {
        compare_blocks(*a[i], *b[j], j + 1 == b.size(), i + 1 == a.size());
        ++i;
        ++j;
      } else {
        // They part: skip the blocks of the side that meets the other's block sooner.
        const std::size_t skip_b = skips(b_at, a[i]->key, j);
        const std::size_t skip_a = skips(a_at, b[j]->key, i);
        const bool neither = skip_a == kNone && skip_b == kNone;
        const bool skip_in_a = neither || skip_b == kNone || (skip_a != kNone && skip_a <= skip_b);
        const bool skip_in_b = neither || !skip_in_a;
        const int next_a = a[i]->first_line, next_b = b[j]->first_line;
        if (skip_in_a) block_in_one(*a[i++], true, next_b, false);
        if (skip_in_b) block_in_one(*b[j++], false, next_a, false);
      }
    }
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  /// The largest table of the line alignment of a pair of blocks (4 MB): an iteration at
  /// IPRINT = 5 with hundreds of variables fits; a larger block is paired line by line.
  static constexpr std::size_t kLargestTable = 1'000'000;

  std::vector<const Block*> compared_blocks(const Printout& p) const {
    std::vector<const Block*> out;
    for (const auto& b : p.blocks)
      if (!b.verdict || options_.compare_verdict) out.push_back(&b);
    return out;
  }

  static std::map<std::string, std::vector<std::size_t>> positions(const std::vector<const Block*>& blocks) {
    std::map<std::string, std::vector<std::size_t>> at;
    for (std::size_t k = 0; k < blocks.size(); ++k) at[blocks[k]->key].push_back(k);
    return at;
  }

  /// How many blocks from `from` on come before the next one with `key` (kNone if none does).
  static std::size_t skips(const std::map<std::string, std::vector<std::size_t>>& at,
                           const std::string& key, std::size_t from) {
    const auto found = at.find(key);
    if (found == at.end()) return kNone;
    const auto next = std::lower_bound(found->second.begin(), found->second.end(), from);
    return next == found->second.end() ? kNone : *next - from;
  }

  void compare_blocks(const Block& x, const Block& y, bool last_of_b, bool last_of_a) {
    compare_lines_in_order(x, x.lines, y.lines, last_of_b, last_of_a);
    if (!options_.ignore_driver_lines) compare_lines_in_order(x, x.driver, y.driver, false, false);
  }

  /// Compares the lines of a pair of blocks in order: the longest common run of lines of the same
  /// layout is matched (a line only one side has shifts no other), the rest is in one only.
  void compare_lines_in_order(const Block& block, const std::vector<Line>& x, const std::vector<Line>& y,
                              bool last_of_b, bool last_of_a) {
    const auto pairs = pair_changes(align(x, y));
    int x_line = block.first_line, y_line = 0;  // the last line seen on each side
    for (const auto& [i, j] : pairs) {
      if (i != kNone && j != kNone) {
        compare_line(block, x[i], y[j]);
        x_line = x[i].number;
        y_line = y[j].number;
      } else if (i != kNone) {
        line_in_one(block, x[i], true, y_line > 0 ? y_line : first_number(y));
      } else {
        line_in_one(block, y[j], false, x_line > 0 ? x_line : first_number(x));
      }
    }
    // The last lines are all on one side, and the other side's file ends there: truncated.
    std::size_t tail = pairs.size();
    while (tail > 0 && pairs[tail - 1].second == kNone) --tail;
    if (tail < pairs.size() && last_of_b) note_truncated("B", b_.last_line, "A", x[pairs[tail].first]);
    tail = pairs.size();
    while (tail > 0 && pairs[tail - 1].first == kNone) --tail;
    if (tail < pairs.size() && last_of_a) note_truncated("A", a_.last_line, "B", y[pairs[tail].second]);
  }

  /// Lines only A has followed by lines only B has (or the other way round) at the same place
  /// are changed lines: paired in order, so that the report shows both ("A ..., B ...", a line
  /// cut at the end of a file against the whole one), the rest of the longer run one-sided.
  static std::vector<std::pair<std::size_t, std::size_t>> pair_changes(
      const std::vector<std::pair<std::size_t, std::size_t>>& pairs) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    auto only_a = [](const auto& p) { return p.second == kNone; };
    auto only_b = [](const auto& p) { return p.first == kNone; };
    for (std::size_t k = 0; k < pairs.size();) {
      std::size_t a_end = k;
      while (a_end < pairs.size() && only_a(pairs[a_end])) ++a_end;
      std::size_t b_end = a_end;
      while (b_end < pairs.size() && only_b(pairs[b_end])) ++b_end;
      if (a_end == k || b_end == a_end) {  // not a run of A's then B's: as aligned
        out.push_back(pairs[k++]);
        continue;
      }
      const std::size_t n = std::min(a_end - k, b_end - a_end);
      for (std::size_t m = 0; m < n; ++m) out.emplace_back(pairs[k + m].first, pairs[a_end + m].second);
      for (std::size_t m = k + n; m < a_end; ++m) out.push_back(pairs[m]);
      for (std::size_t m = a_end + n; m < b_end; ++m) out.push_back(pairs[m]);
      k = b_end;
    }
    return out;
  }

  static int first_number(const std::vector<Line>& lines) { return lines.empty() ? 0 : lines.front().number; }

  /// The longest common subsequence of lines of the same layout (skeleton), as index pairs in
  /// order (kNone on the side a line is missing from). Identical inputs give the diagonal. Blocks
  /// too large for the table are paired in order.
  static std::vector<std::pair<std::size_t, std::size_t>> align(const std::vector<Line>& x,
                                                                const std::vector<Line>& y) {
    const std::size_t n = x.size(), m = y.size();
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    auto same = [&](std::size_t i, std::size_t j) {
      return x[i].split.skeleton == y[j].split.skeleton && x[i].split.numbers.size() == y[j].split.numbers.size();
    };
    if (n * m > kLargestTable || n * m == 0) {
      for (std::size_t k = 0; k < std::max(n, m); ++k) pairs.emplace_back(k < n ? k : kNone, k < m ? k : kNone);
      return pairs;
    }
    // suffix[i][j]: the length of the common subsequence of x[i..] and y[j..].
    std::vector<std::uint32_t> suffix((n + 1) * (m + 1), 0);
    auto at = [&](std::size_t i, std::size_t j) -> std::uint32_t& { return suffix[i * (m + 1) + j]; };
    for (std::size_t i = n; i-- > 0;)
      for (std::size_t j = m; j-- > 0;)
        at(i, j) = same(i, j) ? at(i + 1, j + 1) + 1 : std::max(at(i + 1, j), at(i, j + 1));
    std::size_t i = 0, j = 0;
    while (i < n || j < m) {
      if (i < n && j < m && same(i, j) && at(i, j) == at(i + 1, j + 1) + 1) {
        pairs.emplace_back(i++, j++);
      } else if (j == m || (i < n && at(i + 1, j) >= at(i, j + 1))) {
        pairs.emplace_back(i++, kNone);
      } else {
        pairs.emplace_back(kNone, j++);
      }
    }
    return pairs;
  }

  void compare_line(const Block& block, const Line& a, const Line& b) {
    if (a.split.skeleton != b.split.skeleton || a.split.numbers.size() != b.split.numbers.size()) {
      ++c_.text_differ;
      detail::note_divergence(c_, {block.where, "text", quoted(a), quoted(b), a.number, b.number});
      return;
    }
    for (std::size_t k = 0; k < a.split.numbers.size(); ++k) {
      const PrintedNumber& x = a.split.numbers[k];
      const PrintedNumber& y = b.split.numbers[k];
      const std::string name = k < a.names.size() ? a.names[k] : "number " + std::to_string(k + 1);
      if (!detail::same_layout(x, y)) {
        // A cut number ("0." for 0.38369E-13) is a difference whatever the tolerance.
        ++c_.numbers_compared;
        ++c_.numbers_differ;
        detail::note_divergence(c_, {block.where, name + " (printed in another layout)", x.text, y.text,
                                     a.number, b.number});
      } else if (detail::numbers_differ(x, y, tol_, true, c_)) {
        detail::note_divergence(c_, {block.where, name, x.text, y.text, a.number, b.number});
      }
    }
  }

  /// `line` is in one input only; the other has none there (`near`: its line closest before, or
  /// the first line of its block that follows).
  void line_in_one(const Block& block, const Line& line, bool in_a, int near) {
    ++c_.text_differ;
    // A line of the banner missing (or only in one) is a missing banner, whatever the line.
    const std::string what = block.key == "banner" ? "banner" : "text";
    detail::note_divergence(c_, {block.where, what, in_a ? quoted(line) : kMissing,
                                 in_a ? kMissing : quoted(line), in_a ? line.number : near,
                                 in_a ? near : line.number});
  }

  /// A block only one input has: `next_in_other` is the first line of the other's block there
  /// (0 when the other has ended: it is truncated if the block belongs to a run).
  void block_in_one(const Block& block, bool in_a, int next_in_other, bool other_ended) {
    if (other_ended && block.run > 0 && !block.verdict && !block.lines.empty())
      note_truncated(in_a ? "B" : "A", (in_a ? b_ : a_).last_line, in_a ? "A" : "B", block.lines.front());
    for (const auto& line : block.lines) line_in_one(block, line, in_a, next_in_other);
    if (!options_.ignore_driver_lines)
      for (const auto& line : block.driver) line_in_one(block, line, in_a, next_in_other);
  }

  void note_truncated(const char* ends, int last_line, const char* goes_on, const Line& next) {
    if (!c_.truncated.empty()) return;
    c_.truncated = std::string(ends) + " is truncated at line " + std::to_string(last_line) + " (" +
                   goes_on + " goes on at line " + std::to_string(next.number) + ": " + quoted(next) + ")";
  }

  const Printout& a_;
  const Printout& b_;
  const Tolerance& tol_;
  const PrintoutOptions& options_;
  Comparison& c_;
};

}  // namespace

Comparison compare_printouts(std::string_view a_text, std::string_view b_text, const Tolerance& tol,
                             const PrintoutOptions& options) {
  check_tolerance(tol);
  Comparison c;
  c.kind = InputKind::printout;
  const Printout a = detail::read_printout(a_text);
  const Printout b = detail::read_printout(b_text);
  c.driver_a = a.driver;
  c.driver_b = b.driver;
  c.verdict_a = a.verdict;
  c.verdict_b = b.verdict;
  c.driver_lines_compared = !options.ignore_driver_lines;
  c.verdict_compared = options.compare_verdict;
  PrintoutComparison(a, b, tol, options, c).run();
  return c;
}

}  // namespace conmin_diff
