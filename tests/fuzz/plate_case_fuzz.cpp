// Fuzz target: the case file of `propopt plate` (app/studies/include/propopt/studies/plate/plate_case.hpp), read by the reader
// the command uses (it takes a path: the bytes are written to a scratch file). The plate is not
// solved: the target is the reader and its checks.
#include "fuzz_support.hpp"
#include "propopt/studies/plate/plate_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = propopt::fuzz::write_scratch("plate.json", propopt::fuzz::bytes(data, size));
  propopt::fuzz::accepts([&] { (void)propopt::read_plate_case(file); });
  return 0;
}
