// The scratch folder of the fuzz targets (fuzz_support.hpp).
#include "fuzz_support.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace propopt::fuzz {
namespace {

namespace fs = std::filesystem;

fs::path make_scratch_dir() {
  std::string pattern = (fs::temp_directory_path() / "propopt-fuzz-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("fuzz: cannot create a scratch folder");
  return pattern;
}

void remove_scratch_dir() {
  std::error_code ec;
  fs::remove_all(scratch_dir(), ec);
}

}  // namespace

const fs::path& scratch_dir() {
  static const fs::path dir = [] {
    fs::path d = make_scratch_dir();
    std::atexit(remove_scratch_dir);
    return d;
  }();
  return dir;
}

fs::path write_scratch(const std::string& name, std::string_view text) {
  const fs::path file = scratch_dir() / name;
  fs::create_directories(file.parent_path());
  // A new file each time: ext4 flushes a file truncated to zero to disk (auto_da_alloc), which
  // made every execution wait for the disk.
  std::error_code ec;
  fs::remove(file, ec);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw std::runtime_error("fuzz: cannot write " + file.string());
  return file;
}

void link_reference(const std::string& name) {
  const fs::path link = scratch_dir() / name;
  std::error_code ec;
  if (fs::is_symlink(link, ec)) return;
  fs::create_directory_symlink(fs::path(PROPOPT_SOURCE_DIR) / "reference" / name, link);
}

}  // namespace propopt::fuzz
