// Fuzz target: the case file of `propopt bem` (app/io/case_formats/include/propopt/case_formats/bem_case.hpp), read by the reader the command
// uses (it takes a path: the bytes are written to scratch/cases/bem.json, next to a link to
// reference/propeller-4102, so the data files named by the shipped cases are found).
#include "fuzz_support.hpp"
#include "propopt/case_formats/bem_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  propopt::fuzz::link_reference("propeller-4102");
  const auto file = propopt::fuzz::write_scratch("cases/bem.json", propopt::fuzz::bytes(data, size));
  propopt::fuzz::accepts([&] { (void)propopt::read_bem_case(file); });
  return 0;
}
