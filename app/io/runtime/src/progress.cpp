// The progress display on stderr (progress.hpp).
#include "propopt/runtime/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "propopt/common/number_text.hpp"
#include "propopt/runtime/interrupt.hpp"

namespace propopt {
namespace {

constexpr auto kTerminalInterval = std::chrono::milliseconds(250);  // at most 4 redraws a second
constexpr auto kLogInterval = std::chrono::seconds(10);             // a log gets a line every 10 s

using propopt_common::decimals;
using propopt_common::formatted;

}  // namespace

Progress::Progress(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled), terminal_(enabled && ::isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() { finish(); }

std::string Progress::duration_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[48];
  if (s < 60) std::snprintf(buf, sizeof buf, "%ld s", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%ld h %02ld min", s / 3600, s / 60 % 60);
  return buf;
}

void Progress::phase(std::string name, double total, std::string unit, double expected_seconds, std::string note) {
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  if (finished_) return;
  phase_ = std::move(name);
  unit_ = std::move(unit);
  note_ = std::move(note);
  total_ = total;
  done_ = 0;
  expected_seconds_ = expected_seconds;
  phase_start_ = Clock::now();
  draw_locked(true);
}

void Progress::update(double done, const std::string& note) {
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  if (finished_) return;
  done_ = done;
  if (!note.empty()) note_ = note;
  draw_locked(false);
}

void Progress::finish() {
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  if (line_open_) std::cerr << '\n' << std::flush;
  line_open_ = false;
  set_progress_line_open(false);
  finished_ = true;
}

// "<label>: <phase> <done>/<total> <unit>, <note>, <elapsed>, about <left> left"
std::string Progress::line_locked(Clock::time_point now) const {
  const double elapsed = std::chrono::duration<double>(now - phase_start_).count();
  std::string s = label_ + ": " + phase_;
  const bool counted = total_ > 1 || (total_ == 0 && done_ > 0);  // a phase of one step shows no count
  if (total_ > 1) s += " " + formatted(done_, decimals(0)) + "/" + formatted(total_, decimals(0));
  else if (counted) s += " " + formatted(done_, decimals(0));
  if (!unit_.empty() && counted) s += " " + unit_;
  if (!note_.empty()) s += ", " + note_;
  s += ", " + duration_text(elapsed);
  if (expected_seconds_ > 0 && done_ < std::max(total_, 1.0))
    s += ", about " + duration_text(expected_seconds_ - elapsed) + " left (estimate)";
  else if (total_ > 0 && done_ > 0 && done_ < total_)
    s += ", about " + duration_text(elapsed * (total_ - done_) / done_) + " left";
  return s;
}

void Progress::draw_locked(bool force) {
  const auto now = Clock::now();
  if (!force && now - last_draw_ < (terminal_ ? std::chrono::duration_cast<Clock::duration>(kTerminalInterval)
                                              : std::chrono::duration_cast<Clock::duration>(kLogInterval)))
    return;
  last_draw_ = now;
  const std::string text = line_locked(now);
  if (terminal_) {
    std::cerr << '\r' << text << "\033[K" << std::flush;  // erase what a longer line left
    line_open_ = true;
    set_progress_line_open(true);
  } else {
    std::cerr << text << '\n' << std::flush;
  }
}

}  // namespace propopt
