// Fuzz target: one expression of a CONMIN problem file (muparser with Fortran arithmetic,
// tools/conmin_lab/include/conmin_lab/problem_expression.hpp), given as the raw text of the objective of a fixed
// three-variable problem and read through the problem reader, as `propopt conmin` reads it.
// Faster at reaching the expression compiler than mutating whole JSON files.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "conmin_lab/problem.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nlohmann::json problem = {
      {"variables",
       {{{"name", "x1"}, {"initial", 1.5}, {"lower", -2}, {"upper", 3}},
        {{"name", "x2"}, {"initial", -0.5}},
        {{"name", "x3"}, {"initial", 2}}}},
      {"objective", {{"expression", std::string(propopt::fuzz::bytes(data, size))}}}};
  // Bytes that are not UTF-8 cannot reach the reader inside a JSON string: they are replaced.
  const std::string text = problem.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  propopt::fuzz::accepts([&] {
    const auto p = propopt::parse_conmin_problem(text, "expression.json");
    for (const std::vector<double>& x : {std::vector<double>{0, 0, 0}, std::vector<double>{-2, 1e10, -1e-300},
                                         std::vector<double>{3, -7.25, 0.5}})
      (void)p.objective(x);
  });
  return 0;
}
