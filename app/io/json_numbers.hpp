// Numbers into JSON output: JSON has no NaN/Inf, so such a value (only possible in the failing call
// of an "analysis failed" run, or a quantity that is not defined) is written as null.
#pragma once

#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

namespace propopt {

inline nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

inline nlohmann::json numbers(const std::vector<double>& values) {
  nlohmann::json a = nlohmann::json::array();
  for (const double v : values) a.push_back(number_or_null(v));
  return a;
}

}  // namespace propopt
