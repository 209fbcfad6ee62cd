// Printout comparison: the report is cut into blocks (the heading, the initial information, each
// iteration, the final information; a new banner starts a new run), blocks with the same key are
// aligned, and inside a block the non-blank lines are compared in order. Each number gets a name
// from its context (the vector heading above it and its 1-based index, the words before "=", the
// column header above a row of controls) so that a divergence reads "iteration 4: X(3)".
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "printed_numbers.hpp"

namespace conmin_diff {

namespace {

using detail::PrintedNumber;
using detail::SplitLine;

struct Line {
  int number = 0;  // 1-based in the file
  std::string text;
  SplitLine split;
  std::vector<std::string> names;  // one per number
};

struct Block {
  std::string key;    // "run 1: iteration 4"
  std::string where;  // "iteration 4"
  std::vector<Line> lines;
};

/// The largest row label ("   7)") read as an index: far beyond any design's number of variables
/// or constraints, well inside the range of the index counter.
constexpr double kLargestRowLabel = 1e9;

bool contains(const std::string& s, const char* what) { return s.find(what) != std::string::npos; }

bool numeric_row(const SplitLine& s) {
  if (s.numbers.empty()) return false;
  for (const char ch : s.skeleton)
    if (ch != '#' && ch != ')') return false;
  return true;
}

/// The vector a heading announces ("DECISION VARIABLES (X-VECTOR)" -> "X").
std::string vector_name(const std::string& heading, const std::string& set_context) {
  if (contains(heading, "CONSTRAINT NUMBERS ARE")) return set_context;
  if (contains(heading, "AT LOWER OR UPPER BOUNDS")) return "active side constraints";
  if (contains(heading, "X-VECTOR")) return "X";
  if (contains(heading, "G-VECTOR") || heading == "CONSTRAINT VALUES") return "G";
  if (contains(heading, "GRADIENT OF OBJ")) return "DF";
  if (contains(heading, "S-VECTOR")) return "S";
  if (contains(heading, "PUSH-OFF")) return "THETA";
  if (contains(heading, "SCAL")) return "SCAL";
  if (contains(heading, "LOWER BOUNDS")) return "VLB";
  if (contains(heading, "UPPER BOUNDS")) return "VUB";
  if (contains(heading, "(ISC)")) return "ISC";
  return heading;
}

/// Names the numbers of every line from the context the lines above set.
class Namer {
 public:
  void name(Line& line) {
    const SplitLine& s = line.split;
    if (numeric_row(s)) {
      name_row(line);
      return;
    }
    const std::string text = detail::trim(line.text);
    if (s.numbers.empty()) {
      header_words_ = words_of(text);
      heading_ = text;
      index_ = 0;
      return;
    }
    header_words_.clear();
    if (contains(text, "THERE ARE")) {
      set_context_ = contains(text, "SIDE")       ? "active side constraints"
                     : contains(text, "VIOLATED") ? "violated constraints"
                                                  : "active constraints";
    }
    if (contains(text, "CONSTRAINT NUMBER") || contains(text, "SIDE CONSTRAINT ON VARIABLE")) {
      // The gradient of one active constraint follows (IPRINT >= 4).
      heading_ = (contains(text, "SIDE") ? "grad side constraint " : "grad G ") +
                 s.numbers.back().text;
      index_ = 0;
    }
    for (std::size_t k = 0; k < s.numbers.size(); ++k) {
      std::string before = detail::trim(s.text_before[k], "=,:");
      if (before == "THERE ARE" || before.empty()) {
        const std::string after = k + 1 < s.numbers.size() ? std::string() : s.text_after;
        before = "number of " + (after.empty() ? text : after);
      }
      line.names.push_back(before);
    }
  }

 private:
  static std::vector<std::string> words_of(const std::string& text) {
    std::vector<std::string> words;
    std::string w;
    for (const char ch : text + " ") {
      if (ch == ' ') {
        if (!w.empty()) words.push_back(w);
        w.clear();
      } else {
        w.push_back(ch);
      }
    }
    return words;
  }

  void name_row(Line& line) {
    const SplitLine& s = line.split;
    if (header_words_.size() == s.numbers.size()) {
      // A row of controls under their names (CONTROL PARAMETERS).
      line.names = header_words_;
      return;
    }
    const std::string vec = vector_name(heading_, set_context_);
    std::size_t k = 0;
    if (s.skeleton.size() >= 2 && s.skeleton[0] == '#' && s.skeleton[1] == ')') {
      // "   7)  v v v": the 1-based index of the first value of the row. A label no vector of a
      // printout reaches (beyond kLargestRowLabel, even infinite in a damaged file) is no index:
      // the row's values go on from the rows above.
      const double label = s.numbers[0].value;
      if (std::abs(label) <= kLargestRowLabel) index_ = static_cast<long long>(label) - 1;
      line.names.push_back(vec + " row label");
      k = 1;
    }
    const bool is_set = contains(vec, "constraints");
    for (; k < s.numbers.size(); ++k) {
      ++index_;
      line.names.push_back(is_set ? vec : vec + "(" + std::to_string(index_) + ")");
    }
  }

  std::string heading_;
  std::string set_context_ = "active constraints";
  std::vector<std::string> header_words_;
  long long index_ = 0;  // the last value's index; counting on cannot overflow
};

std::vector<Block> read_blocks(std::string_view text) {
  std::vector<Block> blocks(1);
  int run = 0;
  std::string where = "heading";
  auto start = [&](const std::string& w) {
    where = w;
    blocks.push_back({"run " + std::to_string(run) + ": " + w, w, {}});
  };
  blocks[0].key = "run 0: heading";
  blocks[0].where = where;
  Namer namer;
  detail::for_each_nonblank_line(text, [&](int number, const std::string& raw) {
    Line line{number, raw, detail::split_line(raw), {}};
    const std::string t = detail::trim(raw);
    if (t.find("C O N M I N") != std::string::npos) {
      ++run;
      start("heading");
    } else if (t.rfind("BEGIN ITERATION NUMBER", 0) == 0 && !line.split.numbers.empty()) {
      start("iteration " + line.split.numbers[0].text);
    } else if (t.rfind("ITER =", 0) == 0 && !line.split.numbers.empty()) {
      start("iteration " + line.split.numbers[0].text);  // IPRINT = 2 layout
    } else if (t == "INITIAL FUNCTION INFORMATION") {
      start("initial information");
    } else if (t == "FINAL OPTIMIZATION INFORMATION") {
      start("final information");
    }
    namer.name(line);
    blocks.back().lines.push_back(std::move(line));
  });
  if (run > 1) {
    // Several runs in one file: say which one.
    for (auto& b : blocks) b.where = b.key;
  }
  return blocks;
}

std::string quoted(const Line& l) { return "\"" + detail::trim(l.text) + "\""; }

void compare_lines(const Block& block, const Line& a, const Line& b, const Tolerance& tol,
                   Comparison& c) {
  if (a.split.skeleton != b.split.skeleton || a.split.numbers.size() != b.split.numbers.size()) {
    ++c.text_differ;
    detail::note_divergence(c, {block.where, "text", quoted(a), quoted(b), a.number, b.number});
    return;
  }
  for (std::size_t k = 0; k < a.split.numbers.size(); ++k) {
    const PrintedNumber& x = a.split.numbers[k];
    const PrintedNumber& y = b.split.numbers[k];
    if (detail::numbers_differ(x, y, tol, true, c)) {
      const std::string name = k < a.names.size() ? a.names[k] : "number " + std::to_string(k + 1);
      detail::note_divergence(c, {block.where, name, x.text, y.text, a.number, b.number});
    }
  }
}

void only_in_one(const Block& block, const Line& line, bool in_a, Comparison& c) {
  ++c.text_differ;
  const std::string missing = "(missing)";
  detail::note_divergence(c, {block.where, "text", in_a ? quoted(line) : missing,
                              in_a ? missing : quoted(line), in_a ? line.number : 0,
                              in_a ? 0 : line.number});
}

}  // namespace

Comparison compare_printouts(std::string_view a_text, std::string_view b_text,
                             const Tolerance& tol) {
  Comparison c;
  c.kind = InputKind::printout;
  const auto a = read_blocks(a_text);
  const auto b = read_blocks(b_text);
  std::map<std::string, const Block*> b_by_key;
  for (const auto& block : b) b_by_key.emplace(block.key, &block);
  std::map<std::string, bool> a_keys;
  for (const auto& block : a) {
    a_keys[block.key] = true;
    const auto found = b_by_key.find(block.key);
    if (found == b_by_key.end()) {
      for (const auto& line : block.lines) only_in_one(block, line, true, c);
      continue;
    }
    const Block& other = *found->second;
    const std::size_t n = std::min(block.lines.size(), other.lines.size());
    for (std::size_t k = 0; k < n; ++k) compare_lines(block, block.lines[k], other.lines[k], tol, c);
    for (std::size_t k = n; k < block.lines.size(); ++k) only_in_one(block, block.lines[k], true, c);
    for (std::size_t k = n; k < other.lines.size(); ++k) only_in_one(block, other.lines[k], false, c);
  }
  for (const auto& block : b)
    if (!a_keys.count(block.key))
      for (const auto& line : block.lines) only_in_one(block, line, false, c);
  return c;
}

}  // namespace conmin_diff
