// Fuzz target: a CONMIN problem file (tools/conmin_lab/include/conmin_lab/problem.hpp), from memory. An accepted problem
// is also evaluated at its start, at its bounds and at a far point, as `propopt conmin` would
// evaluate it, so that the compiled expressions are exercised too.
#include <cmath>
#include <string>
#include <vector>

#include "conmin_lab/problem.hpp"
#include "fuzz_support.hpp"

namespace {

void evaluate_everything(const propopt::ConminProblem& p, const std::vector<double>& x) {
  (void)p.evaluate(x);
  if (p.has_objective_gradient()) (void)p.objective_gradient(x);
  for (std::size_t j = 0; j < p.ncon(); ++j)
    if (p.has_constraint_gradient(j)) (void)p.constraint_gradient(j, x);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  propopt::fuzz::accepts([&] {
    const auto p = propopt::parse_conmin_problem(std::string(propopt::fuzz::bytes(data, size)), "fuzz.json");
    evaluate_everything(p, p.initial_in_bounds());
    if (p.has_side_constraints) {
      evaluate_everything(p, p.lower);
      evaluate_everything(p, p.upper);
    }
    std::vector<double> far = p.initial;
    for (double& v : far) v = -1e3 * v - 7.0;
    evaluate_everything(p, far);
  });
  return 0;
}
