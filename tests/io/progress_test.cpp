// The progress display of --allow-large runs (progress.hpp): off, it writes nothing (a run's stderr
// is as before); on, a phase is shown at once with its count, unit and, for a one-step phase with
// an operation count, the estimated time; the durations read as a person would say them.
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>

#include "propopt/runtime/progress.hpp"

namespace {

// std::cerr captured for the lifetime of the object.
class CapturedStderr {
 public:
  CapturedStderr() : previous_(std::cerr.rdbuf(text_.rdbuf())) {}
  ~CapturedStderr() { std::cerr.rdbuf(previous_); }
  std::string text() const { return text_.str(); }

 private:
  std::ostringstream text_;
  std::streambuf* previous_;
};

}  // namespace

TEST(Progress, DisabledWritesNothing) {
  CapturedStderr err;
  {
    propopt::Progress p("propopt plate", false);
    p.phase("assembly", 30, "elements");
    p.update(12);
    p.finish();
  }
  EXPECT_EQ(err.text(), "");
}

// Each phase start is drawn at once (not rate-limited); a one-step phase shows no count.
TEST(Progress, APhaseIsShownAtOnceWithItsCountAndEstimate) {
  CapturedStderr err;
  propopt::Progress p("propopt plate", true);
  p.phase("assembly", 2400, "elements");
  p.phase("factorization", 1, "", 89.0, "5.5e+11 operations");
  p.finish();
  const std::string text = err.text();
  EXPECT_NE(text.find("propopt plate: assembly 0/2400 elements, 0 s"), std::string::npos) << text;
  EXPECT_NE(text.find("propopt plate: factorization, 5.5e+11 operations, 0 s, about 1 min 29 s left (estimate)"),
            std::string::npos)
      << text;
}

TEST(Progress, DurationsReadAsSpoken) {
  EXPECT_EQ(propopt::Progress::duration_text(0.4), "0 s");
  EXPECT_EQ(propopt::Progress::duration_text(59.4), "59 s");
  EXPECT_EQ(propopt::Progress::duration_text(185), "3 min 05 s");
  EXPECT_EQ(propopt::Progress::duration_text(7620), "2 h 07 min");
  EXPECT_EQ(propopt::Progress::duration_text(-3), "0 s");  // an estimate overrun is not negative
}
