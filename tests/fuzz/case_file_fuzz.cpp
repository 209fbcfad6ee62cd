// Fuzz target: the coupled-analysis case file of `analyze`, `sweep`, `optimize` and `reproduce`
// (app/io/case_formats/include/propopt/case_formats/case_file.hpp with its "optimization" block), read by the reader of `optimize`
// (load_optimization_case, which also runs load_case as `analyze` does). It takes a path: the
// bytes are written to scratch/cases/case.json next to a link to reference/propeller-4102.
#include "fuzz_support.hpp"
#include "propopt/studies/optimize/optimize_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  propopt::fuzz::link_reference("propeller-4102");
  const auto file = propopt::fuzz::write_scratch("cases/case.json", propopt::fuzz::bytes(data, size));
  propopt::fuzz::accepts([&] { (void)propopt::load_optimization_case(file); });
  return 0;
}
