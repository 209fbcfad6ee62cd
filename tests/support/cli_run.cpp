#include "cli_run.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <utility>

namespace legacy {

CliResult run_propopt(const std::string& arguments) {
  const std::string command = std::string("cd ") + quoted(PROPOPT_SOURCE_DIR) + " && " +
                              quoted(PROPOPT_BINARY) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  CliResult r;
  char buffer[4096];
  while (fgets(buffer, sizeof buffer, pipe)) r.output += buffer;
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TempDir::TempDir(const std::string& label) {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          ("propopt-" + label + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string quoted(const std::filesystem::path& path) {
  std::string out = "'";
  for (const char c : path.string()) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

nlohmann::json default_case_with_absolute_paths() {
  const std::filesystem::path dir = std::filesystem::path(PROPOPT_SOURCE_DIR) / "reference" / "cases";
  std::ifstream in(dir / "default.json");
  nlohmann::json c = nlohmann::json::parse(in);
  for (auto* key : {&c["propeller"]["stations_csv"], &c["airfoil"]["table"]})
    *key = (dir / key->get<std::string>()).lexically_normal().string();
  return c;
}

}  // namespace legacy

int run_propopt(const std::string& args, std::string* output) {
  legacy::CliResult r = legacy::run_propopt(args);
  if (output) *output = std::move(r.output);
  return r.exit_code;
}
