// propopt/common/number_text.hpp, the one home of propopt's number formats: each named format writes
// the bytes of the printf conversion or stream setting that its outputs were made with before
// (the snapshots and the legacy printouts compare bytes), and a value that is not finite gets each
// output's own word for "no value".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>

#include "propopt/common/number_text.hpp"

namespace {

using namespace propopt_common;

// What `out.precision(p); out << v;` writes: the stream format of the outputs made with streams.
std::string streamed(double v, int precision) {
  std::ostringstream out;
  out.precision(precision);
  out << v;
  return out.str();
}

const double kValues[] = {0.0, -0.0, 1.0, -2.5, 0.1, 1.0 / 3.0, 12345678.9, 1e-7, 6.02214076e23, 1e300, -1e-300,
                          std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max()};

TEST(NumberText, SignificantDigitsAreTheStreamsDefaultFormat) {
  for (const int p : {3, 4, 6, 10, 12, 17})
    for (const double v : kValues) EXPECT_EQ(formatted(v, significant(p)), streamed(v, p)) << v << " at " << p;
}

TEST(NumberText, MessagesShowSixDigitsAndResultsSeventeen) {
  EXPECT_EQ(shown_number(1e300), "1e+300");  // never the 301 digits of std::to_string
  EXPECT_EQ(shown_number(0.1 + 0.2), "0.3");
  EXPECT_EQ(round_trip_number(0.1 + 0.2), "0.30000000000000004");
  for (const double v : kValues) EXPECT_EQ(std::strtod(round_trip_number(v).c_str(), nullptr), v) << v;
}

TEST(NumberText, DecimalsAndSignsAsPrintf) {
  EXPECT_EQ(formatted(2.345, decimals(2)), "2.35");
  EXPECT_EQ(formatted(1234.5, decimals(0)), "1234");
  EXPECT_EQ(formatted(3.0, signed_decimals(1)), "+3.0");
  EXPECT_EQ(formatted(-16.46, signed_significant(3)), "-16.5");
  EXPECT_EQ(formatted(24.6, signed_significant(3)), "+24.6");
}

TEST(NumberText, HugeDecimalsAreWrittenWhole) {
  const std::string text = formatted(1e300, decimals(2));
  EXPECT_EQ(text.size(), 301u + 3u);  // 301 digits, the point and two decimals
  EXPECT_EQ(text.substr(0, 3), "100");
  EXPECT_EQ(text.substr(text.size() - 3), ".00");
  const std::string longest = formatted(-1.0 / 3.0, decimals(600));  // more than any buffer of its own
  EXPECT_EQ(longest.size(), 3u + 600u);
  EXPECT_EQ(longest.substr(0, 8), "-0.33333");
}

TEST(NumberText, EachOutputHasItsWordForNoValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(report_number(nan), "n/a");   // report.md
  EXPECT_EQ(csv_number(-inf), "");        // an empty CSV field
  EXPECT_EQ(plot_number(nan), "NaN");     // gnuplot's missing point
  EXPECT_EQ(formatted(inf, significant(6)), "inf");  // printf's own, where an output always had it
  EXPECT_EQ(report_number(0.123456), "0.1235");
  EXPECT_EQ(csv_number(0.1 + 0.2), "0.3");
  EXPECT_EQ(plot_number(1.0 / 3.0), "0.3333333333");
}

}  // namespace
