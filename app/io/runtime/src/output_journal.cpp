// The commit journal (output_journal.hpp): its text form and the roll-back.
#include "propopt/runtime/output_journal.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <set>

namespace propopt {

namespace fs = std::filesystem;

void (*output_commit_step_hook)() = nullptr;

namespace {

constexpr const char* kHeader = "propopt-journal 1\n";

void put_name(std::string& out, const std::string& name) {
  out += std::to_string(name.size());
  out += ' ';
  out += name;
  out += '\n';
}

// A reader of text(): each call consumes one field or fails (ok false from then on).
struct Reader {
  const std::string& text;
  std::size_t at = 0;
  bool ok = true;

  bool literal(const std::string& s) {
    ok = ok && text.compare(at, s.size(), s) == 0;
    if (ok) at += s.size();
    return ok;
  }
  std::size_t number(char end) {
    std::size_t n = 0, digits = 0;
    while (ok && at < text.size() && text[at] >= '0' && text[at] <= '9' && digits < 12) {
      n = n * 10 + static_cast<std::size_t>(text[at++] - '0');
      ++digits;
    }
    ok = ok && digits > 0 && at < text.size() && text[at] == end;
    if (ok) ++at;
    return n;
  }
  fs::path name() {
    const std::size_t n = number(' ');
    ok = ok && n > 0 && n <= text.size() - at && at + n < text.size() && text[at + n] == '\n';
    if (!ok) return {};
    const fs::path p = text.substr(at, n);
    at += n + 1;
    return p;
  }
  bool done() const { return ok && at == text.size(); }
};

bool plain_relative(const fs::path& p) {
  if (p.empty() || p.is_absolute()) return false;
  for (const auto& part : p)
    if (part.empty() || part == "." || part == "..") return false;
  return true;
}

}  // namespace

int sync_folder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return errno;
  // EINVAL: a file system that cannot sync a folder (some FUSE ones) keeps no journal of its own
  // to wait for; EROFS: nothing was changed there.
  int e = ::fsync(fd) == 0 || errno == EINVAL || errno == EROFS ? 0 : errno;
  if (::close(fd) != 0 && e == 0) e = errno;
  return e;
}

std::string OutputJournal::text() const {
  std::string out = kHeader;
  out += "S ";
  put_name(out, staging.string());
  for (const auto& d : folders) {
    out += "D ";
    put_name(out, d.string());
  }
  for (const auto& f : files) {
    out += f.replaces ? "F 1 " : "F 0 ";
    put_name(out, f.relative.string());
  }
  out += "E " + std::to_string(folders.size()) + " " + std::to_string(files.size()) + "\n";
  return out;
}

std::optional<OutputJournal> OutputJournal::parse(const std::string& text) {
  OutputJournal j;
  Reader r{text};
  r.literal(kHeader);
  r.literal("S ");
  j.staging = r.name();
  while (r.ok && text.compare(r.at, 2, "D ") == 0) {
    r.literal("D ");
    j.folders.push_back(r.name());
  }
  while (r.ok && text.compare(r.at, 2, "F ") == 0) {
    r.literal("F ");
    const std::size_t replaces = r.number(' ');
    j.files.push_back({r.name(), replaces == 1});
    r.ok = r.ok && replaces <= 1;
  }
  r.literal("E ");
  const std::size_t folders = r.number(' ');
  const std::size_t files = r.number('\n');
  if (!r.done() || folders != j.folders.size() || files != j.files.size()) return std::nullopt;
  if (!plain_relative(j.staging) || j.staging.has_parent_path()) return std::nullopt;
  for (const auto& d : j.folders)
    if (!plain_relative(d)) return std::nullopt;
  for (const auto& f : j.files)
    if (!plain_relative(f.relative)) return std::nullopt;
  return j;
}

fs::path OutputJournal::backup(const fs::path& root, std::size_t i) const {
  return root / staging / kBackupFolder / std::to_string(i);
}

int OutputJournal::roll_back(const fs::path& root) const {
  std::set<fs::path> touched{root};
  for (std::size_t k = files.size(); k-- > 0;) {
    const fs::path target = root / files[k].relative;
    const fs::path kept = backup(root, k);
    struct stat st {};
    if (::lstat(kept.c_str(), &st) == 0) {
      if (::rename(kept.c_str(), target.c_str()) != 0) return errno;
    } else if (!files[k].replaces && ::lstat(target.c_str(), &st) == 0) {
      if (::unlink(target.c_str()) != 0) return errno;
    }  // else its rename had not happened (the earlier file, if any, never left its name)
    touched.insert(target.parent_path());
    output_commit_step();
  }
  for (auto it = folders.rbegin(); it != folders.rend(); ++it) {
    // Not empty: it holds something this commit did not put there, so it stays.
    struct stat st {};
    if (::lstat((root / *it).c_str(), &st) == 0 && ::rmdir((root / *it).c_str()) != 0 && errno != ENOTEMPTY) return errno;
    touched.erase(root / *it);
    touched.insert((root / *it).parent_path());
    output_commit_step();
  }
  for (const auto& f : touched)
    if (const int e = sync_folder(f); e != 0 && e != ENOENT) return e;
  output_commit_step();
  return 0;
}

}  // namespace propopt
