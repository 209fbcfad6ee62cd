// The names of the numbers of a printout line ("X(3)", "OBJ", "active constraints", "CT"), from
// the lines above it.
#include <cmath>
#include <string>
#include <vector>

#include "printout_blocks.hpp"

namespace conmin_diff::detail {

namespace {

/// The largest row label ("   7)") read as an index: far beyond any design's number of variables
/// or constraints, well inside the range of the index counter.
constexpr double kLargestRowLabel = 1e9;

bool contains(const std::string& s, const char* what) { return s.find(what) != std::string::npos; }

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

std::vector<std::string> words_of(const std::string& text) {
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

}  // namespace

void Namer::name(Line& line) {
  const SplitLine& s = line.split;
  if (numeric_row(s)) {
    name_row(line);
    return;
  }
  const std::string text = trim(line.text);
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
    heading_ = (contains(text, "SIDE") ? "grad side constraint " : "grad G ") + s.numbers.back().text;
    index_ = 0;
  }
  for (std::size_t k = 0; k < s.numbers.size(); ++k) {
    std::string before = trim(s.text_before[k], "=,:");
    if (before == "THERE ARE" || before.empty()) {
      const std::string after = k + 1 < s.numbers.size() ? std::string() : s.text_after;
      before = "number of " + (after.empty() ? text : after);
    }
    line.names.push_back(before);
  }
}

void Namer::name_row(Line& line) {
  const SplitLine& s = line.split;
  const bool labelled = s.skeleton.size() >= 2 && s.skeleton[0] == '#' && s.skeleton[1] == ')';
  if (!labelled && header_words_.size() == s.numbers.size()) {
    // A row of controls under their names (CONTROL PARAMETERS); a vector's rows have a label.
    line.names = header_words_;
    return;
  }
  const std::string vec = vector_name(heading_, set_context_);
  std::size_t k = 0;
  if (labelled) {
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

}  // namespace conmin_diff::detail
