// The pieces of `propopt optimize` shared with `propopt reproduce`: validation of the operating
// point and the start angles given on the command line.
#pragma once

#include <string>
#include <vector>

#include "propopt/coupling/case.hpp"

namespace propopt {

// J must be in (0, 3], beta75 in [0, 80] degrees; throws InputError naming the option.
OperatingCondition validated_condition(double J, double beta75_deg);

// "0,0" or "-30" -> angles in degrees; throws InputError naming --start.
std::vector<double> parse_angle_list(const std::string& text, const std::string& option);

}  // namespace propopt
