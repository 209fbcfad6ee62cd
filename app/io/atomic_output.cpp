#include "atomic_output.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "errors.hpp"

namespace propopt {

OutputDir::OutputDir(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  if (dir_.empty()) throw InputError("--out: the output folder must not be empty");
  if (std::filesystem::exists(dir_, ec) && !std::filesystem::is_directory(dir_, ec))
    throw InputError("--out: " + dir_.string() + " exists and is not a folder");
  created_ = !std::filesystem::exists(dir_, ec);
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw InputError("--out: cannot create the output folder " + dir_.string() + ": " + ec.message());
}

OutputDir::~OutputDir() {
  if (!committed_) discard();
}

std::filesystem::path OutputDir::temporary_path(const std::filesystem::path& dir, const std::string& name) {
  return dir / ("." + name + "." + std::to_string(::getpid()) + ".tmp");
}

OutputDir::Staged& OutputDir::stage(const std::string& name, const char* caller) {
  if (committed_) throw std::logic_error(std::string(caller) + " after commit");
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
    throw std::invalid_argument(std::string(caller) + ": \"" + name + "\" is not a plain file name");
  auto it = std::find_if(staged_.begin(), staged_.end(), [&](const Staged& s) { return s.name == name; });
  if (it != staged_.end()) return *it;
  staged_.push_back({name, temporary_path(dir_, name)});
  return staged_.back();
}

void OutputDir::adopt(const std::string& name) {
  const Staged& s = stage(name, "OutputDir::adopt");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(s.temporary, ec))
    throw std::runtime_error("cannot stage " + s.temporary.string() + ": no such file");
}

void OutputDir::write(const std::string& name, std::string_view contents) {
  Staged* it = &stage(name, "OutputDir::write");
  std::ofstream out(it->temporary, std::ios::binary | std::ios::trunc);
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  out.close();
  if (!out) throw std::runtime_error("cannot write " + it->temporary.string());
}

void OutputDir::commit() {
  if (committed_) return;
  for (const auto& s : staged_) {
    std::error_code ec;
    std::filesystem::rename(s.temporary, dir_ / s.name, ec);
    if (ec) throw std::runtime_error("cannot rename " + s.temporary.string() + " to " + s.name + ": " + ec.message());
  }
  committed_ = true;
  staged_.clear();
}

void OutputDir::discard() noexcept {
  for (const auto& s : staged_) {
    std::error_code ec;
    std::filesystem::remove(s.temporary, ec);
  }
  staged_.clear();
  // A folder this object created and that stayed empty goes too (remove() refuses non-empty ones).
  std::error_code ec;
  if (created_) std::filesystem::remove(dir_, ec);
}

}  // namespace propopt
