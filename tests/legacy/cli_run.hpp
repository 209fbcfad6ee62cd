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

// Quotes a path for the shell.
std::string quoted(const std::filesystem::path& path);

// reference/cases/default.json of the source tree with its two data paths (propeller.stations_csv,
// airfoil.table) made absolute: an edited copy of it can be written to any folder and run there.
nlohmann::json default_case_with_absolute_paths();

}  // namespace legacy

// legacy::run_propopt's exit code, its output (stdout and stderr together) into *output if given.
// Outside namespace legacy: a call with one argument would be ambiguous with legacy::run_propopt.
int run_propopt(const std::string& args, std::string* output = nullptr);
