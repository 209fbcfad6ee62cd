// Runs the real `propopt` executable (PROPOPT_BINARY) for the legacy and bad-input tests, each
// run in its own fresh temporary folder.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace legacy {

struct CliResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// `propopt <arguments>` with the source tree as working directory.
CliResult run_propopt(const std::string& arguments);

// A new empty folder under the system temporary folder, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& label);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// True in the sanitizer build (PROPOPT_SANITIZE): AddressSanitizer reserves terabytes of shadow
// memory when a program starts and a failed allocation aborts instead of throwing, so a run under
// an address-space limit (ulimit -v, RLIMIT_AS) cannot start there; such tests skip.
constexpr bool built_with_address_sanitizer() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#else
  return false;
#endif
#else
  return false;
#endif
}

// Quotes a path for the shell.
std::string quoted(const std::filesystem::path& path);

// reference/cases/default.json of the source tree with its two data paths (propeller.stations_csv,
// airfoil.table) made absolute: an edited copy of it can be written to any folder and run there.
nlohmann::json default_case_with_absolute_paths();

}  // namespace legacy

// legacy::run_propopt's exit code, its output (stdout and stderr together) into *output if given.
// Outside namespace legacy: a call with one argument would be ambiguous with legacy::run_propopt.
int run_propopt(const std::string& args, std::string* output = nullptr);
