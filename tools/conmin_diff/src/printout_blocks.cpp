// Reading a printout into its blocks, in order. A block starts at the line CONMIN prints first
// in it; a run starts at a banner, or at a heading that follows no banner (a banner deleted or
// never printed), so that the runs of a file with several are told apart in the report.
#include <algorithm>
#include <string>

#include "printout_blocks.hpp"

namespace conmin_diff::detail {

namespace {

/// The block a CONMIN line starts ("" when it starts none).
std::string block_started(const SplitLine& split, const std::string& t, bool banner) {
  if (banner) return "banner";
  if (t == "CONSTRAINED FUNCTION MINIMIZATION" || t == "UNCONSTRAINED FUNCTION MINIMIZATION" ||
      t == "CONTROL PARAMETERS")
    return "heading";
  if (t == "INITIAL FUNCTION INFORMATION") return "initial information";
  if (t == "FINAL OPTIMIZATION INFORMATION") return "final information";
  if (!split.numbers.empty() && (t.rfind("BEGIN ITERATION NUMBER", 0) == 0 || t.rfind("ITER =", 0) == 0))
    return "iteration " + split.numbers[0].text;  // "ITER = n": the IPRINT = 2 layout
  return "";
}

void count(LineCount& c, int line) {
  if (c.count++ == 0) c.first_line = line;
}

}  // namespace

Printout read_printout(std::string_view text) {
  Printout p;
  p.blocks.push_back({"before the banner", "before the banner", false, 1, 0, {}, {}});
  int run = 0;
  Namer namer;
  // A file that does not end with a line end was cut: its last line is CONMIN's, cut short (it
  // is compared with the other file's line, not taken for the driver's).
  const bool cut = !text.empty() && text.back() != '\n';
  const auto last = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  for_each_nonblank_line(text, [&](int number, const std::string& raw) {
    p.last_line = number;
    Line line{number, raw, split_line(raw), {}};
    const std::string t = trim(raw);
    const bool banner = banner_line(line.split, t);
    const bool conmin = written_by_conmin(line.split, t) || (cut && number == last);
    Block& current = p.blocks.back();
    std::string starts = conmin ? block_started(line.split, t, banner) : std::string();
    if (verdict_heading(t)) starts = "verdict";
    // A block goes on while its own kind repeats (the lines of the banner box, a heading that
    // names the minimization and then the control parameters).
    const bool same_kind = (starts == "banner" || starts == "heading") && current.key == starts;
    if (current.verdict && starts != "banner" && starts != "heading") starts.clear();
    if (!starts.empty() && !same_kind) {
      if (starts == "banner" || (starts == "heading" && current.key != "banner")) ++run;
      p.blocks.push_back({starts, starts, starts == "verdict", number, run, {}, {}});
    }
    Block& block = p.blocks.back();
    if (block.verdict) {
      count(p.verdict, number);
    } else if (!conmin) {
      count(p.driver, number);
      block.driver.push_back(std::move(line));
      return;
    }
    namer.name(line);
    block.lines.push_back(std::move(line));
  });
  if (run > 1)  // several runs in one file: say which one
    for (auto& b : p.blocks)
      if (b.run > 0) b.where = "run " + std::to_string(b.run) + ": " + b.key;
  return p;
}

}  // namespace conmin_diff::detail
