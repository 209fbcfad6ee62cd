// A progress display on stderr for long runs (`--allow-large`): the phase, done/total and an
// estimate of the time left, never on stdout and never in --out.
//
// At a terminal the line is redrawn in place at most 4 times a second; elsewhere (a log file, a
// pipe) a line is written when a phase starts and then at most one every 10 seconds, so that a log
// of an hour's run stays short. The time left is the phase's elapsed time scaled by the units left
// (done/total), or, for a phase of one uninterruptible step (a factorization), its expected time
// (an operation count at limits::kRoughFlopsPerSecond) minus the time spent. Thread-safe.
//
//   Progress progress("propopt plate", allow_large);
//   progress.phase("assembly", elements, "elements");
//   for (...) progress.update(e + 1);
//   progress.phase("factorization", 1, "", expected_seconds, "5.5e11 operations");
//   progress.finish();
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace propopt {

class Progress {
 public:
  // `enabled` false: every call does nothing (the run's stderr is as without the display).
  Progress(std::string label, bool enabled);
  ~Progress();  // finish()
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  bool enabled() const { return enabled_; }  // as constructed (finish() does not change it)

  // Starts a phase of `total` units (0: not known beforehand) named `unit`; expected_seconds > 0:
  // the estimate of its duration; `note` is shown after the count. Drawn at once.
  void phase(std::string name, double total, std::string unit = "", double expected_seconds = 0,
             std::string note = "");
  // `done` units of the phase (rate-limited); `note` replaces the phase's note when not empty.
  void update(double done, const std::string& note = "");
  // Ends the display: a terminal line gets its newline. Later calls do nothing.
  void finish();

  // "12 s", "3 min 05 s", "2 h 07 min" (for the display and its tests).
  static std::string duration_text(double seconds);

 private:
  using Clock = std::chrono::steady_clock;
  void draw_locked(bool force);
  std::string line_locked(Clock::time_point now) const;

  std::string label_;
  const bool enabled_;
  const bool terminal_;
  bool finished_ = false;
  bool line_open_ = false;  // a terminal line without its newline
  std::mutex mutex_;
  std::string phase_, unit_, note_;
  double total_ = 0, done_ = 0, expected_seconds_ = 0;
  Clock::time_point phase_start_{}, last_draw_{};
};

}  // namespace propopt
