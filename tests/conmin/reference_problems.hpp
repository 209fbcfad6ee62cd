// C++ versions of the legacy reference problems (reference/conmin-legacy/<case>/problem.md), as
// conmin::Problem callbacks, for end-to-end runs of the callback API against the legacy traces.
#pragma once

#include <conmin/conmin.hpp>
#include <string>
#include <vector>

namespace conmin_test {

struct ReferenceProblem {
  conmin::Problem problem;
  std::vector<double> x0;
};

/// "rosen_suzuki", "tp37", "rosenbrock2d", "extrosen10", "quad5", "hs21", "hs35",
/// "three_bar_truss". Throws std::invalid_argument for another name.
ReferenceProblem reference_problem(const std::string& name);

}  // namespace conmin_test
