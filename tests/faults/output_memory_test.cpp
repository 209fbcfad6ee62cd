// Memory exhaustion while the outputs are built: `propopt conmin` on a problem whose
// trace is 4.3 MB (200 variables, about 800 requests), run under address-space limits (ulimit
// -v) around the least it needs. At every limit the run is either complete (exit 0, every file as
// a run without a limit writes it) or exit 5 "out of memory" with no --out folder; never exit 0
// with trace.csv cut short (before the fix: exactly 4,194,304 bytes, the text stream's last
// doubling that failed silently).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_run.hpp"  // legacy::TempDir
#include "fault_run.hpp"

namespace fs = std::filesystem;

namespace {

// min sum (x_i - c_i)^2 in 200 variables with finite-difference gradients: a wide trace, quickly.
void write_wide_problem(const fs::path& file) {
  std::ofstream f(file);
  f << "{\"name\": \"wide\", \"variables\": [";
  for (int i = 1; i <= 200; ++i)
    f << (i > 1 ? ", " : "") << "{\"name\": \"x" << i << "\", \"initial\": " << 1.0 + 0.001 * i
      << ", \"lower\": -10, \"upper\": 10}";
  f << "], \"objective\": {\"expression\": \"";
  for (int i = 1; i <= 200; ++i) f << (i > 1 ? "+" : "") << "(x" << i << "-" << 0.5 + 0.0001 * i << ")^2";
  f << "\"}, \"constraints\": [], \"options\": {\"ITMAX\": 40, \"IPRINT\": 0}}\n";
}

// "" when `got` is `want`, else the first file that differs and its sizes (the texts are MBs).
std::string first_difference(const faults::Listing& got, const faults::Listing& want) {
  for (const auto& [name, text] : want) {
    const auto it = got.find(name);
    if (it == got.end()) return name + " missing";
    if (it->second != text)
      return name + ": " + std::to_string(it->second.size()) + " bytes, not the " + std::to_string(text.size()) + " meant";
  }
  return got.size() == want.size() ? "" : "files that a complete run does not write";
}

}  // namespace

TEST(OutputFaults, OutOfMemoryWhileTheOutputsAreBuiltIsExit5AndCommitsNothing) {
  if (legacy::built_with_address_sanitizer()) GTEST_SKIP() << "an address-space limit cannot hold an AddressSanitizer build";
  const legacy::TempDir tmp("fault-memory");
  const fs::path problem = tmp / "wide.json";
  write_wide_problem(problem);
  const fs::path out = tmp / "out";
  std::string output;
  ASSERT_EQ(faults::run({"conmin", problem.string(), "--out", out.string()}, &output), 0) << output;
  const faults::Listing complete = faults::listing(out);
  ASSERT_GT(complete.at("trace.csv").size(), 4000000u);
  fs::remove_all(out);

  // Bisection of the least limit that completes, every run checked on the way.
  rlim_t failing = rlim_t{16} << 20, passing = rlim_t{1} << 30;
  int out_of_memory = 0;
  while (passing - failing > (rlim_t{256} << 10)) {
    const rlim_t limit = failing + (passing - failing) / 2;
    const int code = faults::run({"conmin", problem.string(), "--out", out.string()}, &output, RLIM_INFINITY, false, limit);
    const std::string at = "at a limit of " + std::to_string(limit >> 10) + " KiB: " + output;
    if (code == 0) {
      EXPECT_EQ(first_difference(faults::listing(out), complete), "") << at;  // never a file cut short
      passing = limit;
    } else {
      if (output.find("error while loading shared libraries") == std::string::npos) {  // it started
        EXPECT_EQ(code, 5) << at;
        EXPECT_NE(output.find("propopt: out of memory"), std::string::npos) << at;
        ++out_of_memory;
      }
      EXPECT_FALSE(fs::exists(out)) << at;
      failing = limit;
    }
    fs::remove_all(out);
  }
  EXPECT_GT(out_of_memory, 0);  // the bisection ran out of memory at least once after starting
}
