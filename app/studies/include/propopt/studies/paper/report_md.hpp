// report.md of `propopt reproduce`: the paper's tables with our numbers beside them and the
// difference, the model (inflow, propeller proxy, assumptions), the calibration, whether each
// published optimum is an optimum of our model (the grid over the whole square), and the paper's
// own inconsistencies with what we assumed for each.
#pragma once

#include <string>

#include "propopt/studies/paper/reproduce.hpp"

namespace propopt {

std::string report_markdown(const ReproductionResult& result, const ReproduceSettings& settings);

}  // namespace propopt
