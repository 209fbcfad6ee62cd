// Fuzz target: the inputs of `propopt conmin-diff` (tools/conmin_diff): CONMIN printouts and call
// traces. The bytes are two inputs A and B separated by the line "--8<--" (without it A = B); the
// tool's own conmin_diff::InputError is its typed rejection (the command maps it to exit 2).
// Oracle: every input compared with itself is "same" (with or without the driver's lines and
// the verdict), whatever the tolerance; anything else aborts.
#include <conmin_diff/conmin_diff.hpp>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace {

constexpr std::string_view kSeparator = "\n--8<--\n";

template <class Read>
void accepts(Read&& read) {
  try {
    read();
  } catch (const conmin_diff::InputError&) {
  }
}

/// Aborts unless `text` compared with itself is the same (InputError: not a printout or trace).
void same_as_itself(std::string_view text, const conmin_diff::Tolerance& tolerance,
                    const conmin_diff::PrintoutOptions& options) {
  try {
    const auto c = conmin_diff::compare(text, text, tolerance, options);
    if (c.same()) return;
    std::fprintf(stderr, "conmin_diff: an input differs from itself:\n%s", conmin_diff::describe(c).c_str());
    std::abort();
  } catch (const conmin_diff::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto cut = text.find(kSeparator);
  const auto a = text.substr(0, cut);
  const auto b = cut == std::string_view::npos ? a : text.substr(cut + kSeparator.size());
  accepts([&] { (void)conmin_diff::detect_kind(a, "A"); });
  // The default tolerance, or none (every difference is then a difference or round-off).
  const conmin_diff::Tolerance tolerance = size % 2 ? conmin_diff::Tolerance{0.0, 0.0} : conmin_diff::Tolerance{};
  accepts([&] { (void)conmin_diff::describe(conmin_diff::compare(a, b, tolerance)); });
  const bool flags = (size / 2) % 2 != 0;
  const conmin_diff::PrintoutOptions options{flags, flags};
  same_as_itself(a, tolerance, options);
  if (b.data() != a.data()) same_as_itself(b, tolerance, options);
  return 0;
}
