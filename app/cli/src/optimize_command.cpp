#include "propopt/cli/optimize_command.hpp"

#include <charconv>
#include <cmath>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"

namespace propopt {

OperatingCondition validated_condition(double J, double beta75_deg) {
  check_range(ranges::advance_ratio, J, "--J");
  check_range(ranges::beta75_deg, beta75_deg, "--beta75");
  return {J, beta75_deg};
}

std::vector<double> parse_angle_list(const std::string& text, const std::string& option) {
  std::vector<double> angles;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, end - begin);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(v))
      throw InputError(option + " '" + text + "' must be a comma-separated list of angles in degrees");
    if (v < -90.0 || v > 90.0) throw InputError(option + ": every angle must be in -90..90 (got " + item + ")");
    angles.push_back(v);
    begin = end + 1;
  }
  return angles;
}

}  // namespace propopt
