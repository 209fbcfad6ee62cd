// Fuzz target: the value lists of the command line: start:stop:step ranges and comma lists of
// numbers (--theta, --J, --beta75, --values: parse_value_list, app/studies/include/propopt/studies/sweep/sweep.hpp) and the
// comma lists of names (--variants, --tables: split_list, app/cli/include/propopt/cli/comma_list.hpp).
#include <string>

#include "fuzz_support.hpp"
#include "propopt/cli/comma_list.hpp"
#include "propopt/studies/sweep/sweep.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = propopt::fuzz::bytes(data, size);
  propopt::fuzz::accepts([&] { (void)propopt::parse_value_list(text, "--theta"); });
  propopt::fuzz::accepts([&] { (void)propopt::split_list(std::string(text), "--variants"); });
  return 0;
}
