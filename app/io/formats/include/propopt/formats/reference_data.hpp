// Where the shipped reference data (reference/: the default case, the paper's tables, ...) is:
// found next to the executable, so that an installed propopt runs without the source checkout.
#pragma once

#include <filesystem>

namespace propopt {

/// The reference folder: $PROPOPT_REFERENCE_DIR if set, else the nearest
/// <ancestor of the executable's folder>/share/propopt/reference: <build>/share/... in the build
/// tree (CMake links it to the checkout's reference/), <prefix>/share/... in an install tree
/// (<prefix>/bin/propopt). Throws InputError naming the places tried when there is none.
std::filesystem::path reference_dir();

}  // namespace propopt
