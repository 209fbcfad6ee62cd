// The message of the InputError a reader or an edit throws, or "(accepted)": what the io tests
// compare word for word against the key path and the range of input_ranges.hpp.
#pragma once

#include <functional>
#include <string>

#include "propopt/base/errors.hpp"

namespace propopt::io_test {

inline std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace propopt::io_test
