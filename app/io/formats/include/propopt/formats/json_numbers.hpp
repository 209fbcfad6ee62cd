// Numbers into JSON output: JSON has no NaN/Inf, so such a value (only possible in the failing call
// of an "analysis failed" run, or a quantity that is not defined) is written as null.
#pragma once

#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

namespace propopt {

inline nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// 0-based constraint indices as 1-based numbers, as the legacy print and result.json show them.
inline nlohmann::json one_based(const std::vector<int>& indices) {
  nlohmann::json a = nlohmann::json::array();
  for (const int k : indices) a.push_back(k + 1);
  return a;
}

inline nlohmann::json numbers(const std::vector<double>& values) {
  nlohmann::json a = nlohmann::json::array();
  for (const double v : values) a.push_back(number_or_null(v));
  return a;
}

}  // namespace propopt
