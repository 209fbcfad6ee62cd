// What every fuzz target of tests/fuzz shares: the rule for an expected rejection, and a private
// scratch folder for readers that only take paths.
//
// A harness hands its bytes to one reader. The project's typed errors (propopt::InputError,
// propopt::AnalysisError) are the reader's documented answer to bad input and end the run
// quietly; anything else escaping (another exception type, a sanitizer report, a timeout or an
// allocation beyond libFuzzer's limit) is a finding: an uncaught exception reaches std::terminate
// and libFuzzer saves the input as a crash.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "propopt/base/errors.hpp"

namespace propopt::fuzz {

inline std::string_view bytes(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs `read`; returns true when it accepted the input, false on a typed rejection.
template <class Read>
bool accepts(Read&& read) {
  try {
    read();
    return true;
  } catch (const InputError&) {
  } catch (const AnalysisError&) {
  }
  return false;
}

// A folder of this process under the system temporary folder (each libFuzzer worker has its own),
// removed at exit. The readers that take only paths read the input from a file written here.
const std::filesystem::path& scratch_dir();

// Writes `text` to scratch_dir() / name (creating its parent folders) and returns the path.
std::filesystem::path write_scratch(const std::string& name, std::string_view text);

// Links scratch_dir() / name to the checkout's reference/<name> (once), so that a case file in
// scratch_dir()/cases/ finds its data files by the relative paths the shipped cases use
// ("../propeller-4102/geometry.csv").
void link_reference(const std::string& name);

}  // namespace propopt::fuzz
