// Locating reference/ relative to the running executable (Linux: /proc/self/exe), with no path of
// the source checkout compiled in.
#include "propopt/formats/reference_data.hpp"

#include <cstdlib>
#include <string>
#include <system_error>

#include "propopt/base/errors.hpp"

namespace propopt {

std::filesystem::path reference_dir() {
  if (const char* env = std::getenv("PROPOPT_REFERENCE_DIR"); env && *env) return env;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("cannot locate the propopt executable to find its reference data; "
                           "set PROPOPT_REFERENCE_DIR");
  // The nearest <ancestor>/share/propopt/reference: <build>/share/... for the build tree's
  // executables (propopt, the test programs below it), <prefix>/share/... when installed.
  std::string tried;
  for (auto dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    const auto c = dir / "share" / "propopt" / "reference";
    if (std::filesystem::is_directory(c, ec)) return c;
    tried += (tried.empty() ? "" : ", ") + c.string();
    if (dir == dir.parent_path()) break;
  }
  throw InputError("no reference data found (tried " + tried + "); set PROPOPT_REFERENCE_DIR");
}

}  // namespace propopt
