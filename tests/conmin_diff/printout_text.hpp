// Test helpers of the conmin_diff tests: a printout read from reference/ and edited line by line.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace printout_text {

inline const std::string kLegacy = std::string(PROPOPT_SOURCE_DIR) + "/reference/conmin-legacy/";

inline std::string read(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string l; std::getline(s, l);) out.push_back(l);
  return out;
}

/// Lines [from, to) joined, each with its newline.
inline std::string join(const std::vector<std::string>& lines, std::size_t from = 0,
                        std::size_t to = std::string::npos) {
  std::string t;
  for (std::size_t k = from; k < lines.size() && k < to; ++k) t += lines[k] + "\n";
  return t;
}

/// Index of the first line at or after `from` containing `what` (fails the test if none).
inline std::size_t find_line(const std::vector<std::string>& lines, const std::string& what,
                             std::size_t from = 0) {
  for (std::size_t k = from; k < lines.size(); ++k)
    if (lines[k].find(what) != std::string::npos) return k;
  ADD_FAILURE() << "no line with " << what;
  return lines.size();
}

}  // namespace printout_text
