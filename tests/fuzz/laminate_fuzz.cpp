// Fuzz target: the stacking-sequence notation ("[0/90/theta]s", app/coupling/include/propopt/coupling/laminate_spec.hpp)
// of --laminate and the case's "laminate.stack". An accepted stack is expanded with values for
// its variables (and with one value too few, which must be a typed rejection) and printed.
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "propopt/coupling/laminate_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  propopt::fuzz::accepts([&] {
    const auto spec = propopt::parse_laminate(propopt::fuzz::bytes(data, size));
    std::vector<double> values(spec.variables.size(), 30.0);
    const auto angles = spec.ply_angles(values);
    (void)propopt::format_stack(angles);
    (void)spec.ply_count();
    if (!values.empty()) {
      values.pop_back();
      propopt::fuzz::accepts([&] { (void)spec.ply_angles(values); });
    }
  });
  return 0;
}
