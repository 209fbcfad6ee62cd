// The run's output transaction (atomic_output.hpp): lock, staging folder, final renames.
#include "propopt/runtime/atomic_output.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <mutex>
#include <set>
#include <system_error>
#include <vector>

#include "propopt/base/errors.hpp"
#include "propopt/common/printable.hpp"
#include "propopt/runtime/interrupt.hpp"
#include "propopt/runtime/output_journal.hpp"
#include "propopt/runtime/quit_cleanup.hpp"

namespace propopt {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStagingPrefix = ".propopt-staging.";
constexpr const char* kTemporaryPrefix = ".propopt-tmp.";

std::atomic<unsigned long> counter{0};

std::string reason(int error) { return std::strerror(error); }

fs::path normalized(const fs::path& p) {
  fs::path a = fs::absolute(p).lexically_normal();
  if (a.filename().empty() && a.has_parent_path() && a != a.root_path()) a = a.parent_path();
  return a;
}

// `p` relative to `root` when p is root or inside it.
bool inside(const fs::path& root, const fs::path& p, fs::path& relative) {
  const fs::path rel = p.lexically_relative(root);
  if (rel.empty() || *rel.begin() == "..") return false;
  relative = rel == "." ? fs::path() : rel;
  return true;
}

bool is_folder(const fs::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool exists_no_follow(const fs::path& p, struct stat& st) { return ::lstat(p.c_str(), &st) == 0; }

// mkdir; true if made, false if it was there; errno otherwise.
bool make_folder(const fs::path& p, int& error) {
  if (::mkdir(p.c_str(), 0777) == 0) return true;
  error = errno != EEXIST ? errno : is_folder(p) ? 0 : ENOTDIR;  // a file of that name: not a folder
  return false;
}

// Writes, fsyncs (unless `sync` is false: a staged file, made durable by the commit's syncfs) and
// closes; the errno of the first failure, 0 on success.
int write_durably(const fs::path& file, std::string_view contents, bool sync = true) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return errno;
  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = n < 0 ? errno : EIO;
      ::close(fd);
      return e;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  // The bytes on file are the bytes meant (a file system that took fewer without an error is EIO).
  struct stat st {};
  int e = ::fstat(fd, &st) != 0 ? errno : static_cast<std::size_t>(st.st_size) != contents.size() ? EIO : 0;
  if (e == 0 && sync && ::fsync(fd) != 0) e = errno;
  if (::close(fd) != 0 && e == 0) e = errno;
  return e;
}

void check_relative(const fs::path& name) {
  if (name.empty() || name.is_absolute())
    throw std::invalid_argument("OutputDir: \"" + name.string() + "\" is not a relative file name");
  for (const auto& part : name)
    if (part.empty() || part == "." || part == "..")
      throw std::invalid_argument("OutputDir: \"" + name.string() + "\" is not a plain relative file name");
}

}  // namespace

struct OutputDir::Run {
  fs::path given;                // --out as the user wrote it
  fs::path root;                 // absolute
  fs::path staging;              // root/.propopt-staging.<pid>.<n>
  std::vector<fs::path> created;  // folders this run made, outermost first
  // The staging and the created folders, for a forced quit (a second Ctrl-C) to remove them: each
  // registered before it is made, released after it is removed or holds the result.
  std::vector<std::unique_ptr<QuitCleanup>> quit_marks;
  int lock_fd = -1;
  std::mutex mutex;  // folder creation inside the staging

  void open();
  void write(const fs::path& relative, std::string_view contents);
  fs::path folder(const fs::path& relative);  // made inside the staging
  struct Tree {
    std::vector<fs::path> folders, files;  // relative, temporaries left out
  };
  Tree staged_tree();  // OutputError if a file's final name is taken by a folder
  void commit();
  // The commit's folders and renames (the journal hot); the failure, or "" when all are on disk.
  std::string move_into_place(const OutputJournal& journal, const std::vector<bool>& aside);
  [[noreturn]] void roll_back_and_fail(const OutputJournal& journal, const std::string& failure);
  void recover();  // rolls back a commit that a killed run left half-done (its journal)
  void close() noexcept;
  // Ends the staging's life for covering() and settle() (which read it under registry_mutex);
  // returns the folder, for close() to remove.
  fs::path release_staging() noexcept;
  [[noreturn]] void fail(const std::string& message) {
    close();
    throw OutputError(message);
  }
  fs::path final_path(const fs::path& relative) const { return relative.empty() ? given : given / relative; }
};

namespace {
std::mutex registry_mutex;
std::vector<std::weak_ptr<OutputDir::Run>> open_runs;

// The open run whose root contains `folder` (its relative path in `relative`).
std::shared_ptr<OutputDir::Run> covering(const fs::path& folder, fs::path& relative) {
  const fs::path abs = normalized(folder);
  std::lock_guard lock(registry_mutex);
  for (const auto& w : open_runs) {
    auto r = w.lock();
    if (!r) continue;
    fs::path in_staging;
    if (!r->staging.empty() && inside(r->staging, abs, in_staging)) return nullptr;  // already a staged place
    if (inside(r->root, abs, relative)) return r;
  }
  return nullptr;
}

void unregister(const OutputDir::Run* run) {
  std::lock_guard lock(registry_mutex);
  open_runs.erase(std::remove_if(open_runs.begin(), open_runs.end(),
                                 [&](const auto& w) {
                                   auto r = w.lock();
                                   return !r || r.get() == run;
                                 }),
                  open_runs.end());
}
}  // namespace

void OutputDir::Run::open() {
  struct stat st {};
  if (::stat(root.c_str(), &st) == 0 && !S_ISDIR(st.st_mode))
    throw OutputError("--out " + given.string() + ": exists and is not a folder");
  // The missing folders from the top down, each remembered so that a failed run removes it again.
  fs::path p;
  for (const auto& part : root) {
    p /= part;
    int error = 0;
    auto mark = is_folder(p) ? nullptr : std::make_unique<QuitCleanup>(QuitCleanup::folder, p);
    if (make_folder(p, error)) {
      created.push_back(p);
      if (mark) quit_marks.push_back(std::move(mark));
    } else if (error != 0) {
      fail("--out " + given.string() + ": cannot create the folder " + given.string() + ": " + reason(error));
    }
  }
  lock_fd = ::open(root.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock_fd < 0) fail("--out " + given.string() + ": cannot open the folder: " + reason(errno));
  if (::flock(lock_fd, LOCK_EX | LOCK_NB) != 0) {
    created.clear();  // the run holding the lock may have made the folder too: it is its now
    fail("--out " + given.string() + ": in use by another propopt run (it holds the folder's lock); "
         "wait for it to end or choose another folder");
  }
  recover();  // before anything else: a killed commit's journal and backups are in its staging
  // Staging folders of runs that were killed: nobody else can own them while we hold the lock.
  std::error_code ec;
  for (fs::directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().filename().string().rfind(kStagingPrefix, 0) == 0) {
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
  staging = root / (kStagingPrefix + std::to_string(::getpid()) + "." + std::to_string(counter++));
  quit_marks.push_back(std::make_unique<QuitCleanup>(QuitCleanup::tree, staging));
  int error = 0;
  if (!make_folder(staging, error))
    fail("--out " + given.string() + ": cannot write in the folder: " + reason(error ? error : EEXIST));
}

fs::path OutputDir::Run::folder(const fs::path& relative) {
  std::lock_guard lock(mutex);
  if (staging.empty()) throw std::logic_error("OutputDir: " + final_path(relative).string() + " used after the run ended");
  fs::path p = staging;
  for (const auto& part : relative) {
    p /= part;
    int error = 0;
    make_folder(p, error);
    if (error != 0) throw OutputError("cannot create the folder " + final_path(relative).string() + ": " + reason(error));
  }
  return p;
}

void OutputDir::Run::write(const fs::path& relative, std::string_view contents) {
  throw_if_interrupted();
  if (staging.empty()) throw std::logic_error("OutputDir: write to " + final_path(relative).string() + " after the run ended");
  const fs::path staged = folder(relative.parent_path()) / relative.filename();
  if (const int e = write_durably(staged, contents, false))
    throw OutputError("cannot write " + final_path(relative).string() + ": " + reason(e));
}

OutputDir::Run::Tree OutputDir::Run::staged_tree() {
  Tree tree;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(staging, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path rel = it->path().lexically_relative(staging);
    if (rel.filename().string().rfind(kTemporaryPrefix, 0) == 0) continue;
    (it->is_directory() ? tree.folders : tree.files).push_back(rel);
  }
  if (ec) fail("cannot read the staged outputs in " + given.string() + ": " + ec.message());
  std::sort(tree.folders.begin(), tree.folders.end());  // parents first
  std::sort(tree.files.begin(), tree.files.end());      // a fixed order of the renames
  for (const auto& f : tree.folders) {
    // A link would carry files out of --out (X/histories -> elsewhere): refused, never followed
    // and never replaced, since propopt removes nothing it did not write.
    struct stat st {};
    if (!exists_no_follow(root / f, st)) continue;
    if (S_ISLNK(st.st_mode))
      fail("cannot write in " + final_path(f).string() + ": it is a symbolic link, and propopt writes only inside --out " +
           "(it follows no link there); remove the link or choose another --out");
    if (!S_ISDIR(st.st_mode)) fail("cannot create the folder " + final_path(f).string() + ": " + reason(ENOTDIR));
  }
  for (const auto& f : tree.files) {
    struct stat st {};
    if (exists_no_follow(root / f, st) && S_ISDIR(st.st_mode))
      fail("cannot write " + final_path(f).string() + ": a folder of that name is in the way");
  }
  return tree;
}

void OutputDir::Run::commit() {
  throw_if_interrupted();
  const Tree tree = staged_tree();
  OutputJournal journal;
  journal.staging = staging.filename();
  int error = 0;
  if (!make_folder(staging / OutputJournal::kBackupFolder, error) && error)
    fail("cannot write in " + given.string() + ": " + reason(error));
  struct stat st {};
  for (const auto& f : tree.folders)
    if (!exists_no_follow(root / f, st)) journal.folders.push_back(f);
  // The earlier files kept as hard links before anything changes; a file system without hard
  // links (FAT) moves each aside just before its rename instead.
  std::vector<bool> aside(tree.files.size(), false);
  for (std::size_t i = 0; i < tree.files.size(); ++i) {
    const fs::path target = root / tree.files[i];
    const bool replaces = exists_no_follow(target, st);
    journal.files.push_back({tree.files[i], replaces});
    aside[i] = replaces && ::link(target.c_str(), journal.backup(root, i).c_str()) != 0;
    output_commit_step();
  }
  // Every staged file, backup and the journal on disk before the journal appears (one syncfs:
  // far cheaper than an fsync a file).
  const fs::path written = staging / OutputJournal::kName;
  if (const int e = write_durably(written, journal.text(), false)) fail("cannot write in " + given.string() + ": " + reason(e));
  if (::syncfs(lock_fd) != 0) fail("cannot write the outputs in " + given.string() + ": " + reason(errno));
  output_commit_step();

  SignalBlock block;  // no signal stops the commit half-way (SIGKILL and power loss: the journal)
  const fs::path hot = root / OutputJournal::kName;
  if (::rename(written.c_str(), hot.c_str()) != 0) fail("cannot write in " + given.string() + ": " + reason(errno));
  if (const int e = sync_folder(root)) {
    ::unlink(hot.c_str());
    fail("cannot write in " + given.string() + ": " + reason(e));
  }
  output_commit_step();
  std::string failure = move_into_place(journal, aside);
  if (failure.empty() && ::unlink(hot.c_str()) != 0) failure = "cannot write in " + given.string() + ": " + reason(errno);
  if (!failure.empty()) roll_back_and_fail(journal, failure);
  output_commit_step();  // the commit point: the journal is gone
  if (const int e = sync_folder(root)) {
    release_staging();  // kept: should the journal come back after a power loss, its backups are needed
    fail("cannot write in " + given.string() + ": " + reason(e));
  }
  output_commit_step();
  created.clear();  // they hold the result now
  close();
}

std::string OutputDir::Run::move_into_place(const OutputJournal& journal, const std::vector<bool>& aside) {
  std::set<fs::path> touched;
  for (const auto& d : journal.folders) {
    if (::mkdir((root / d).c_str(), 0777) != 0) return "cannot create the folder " + final_path(d).string() + ": " + reason(errno);
    touched.insert((root / d).parent_path());
    output_commit_step();
  }
  for (std::size_t i = 0; i < journal.files.size(); ++i) {
    const fs::path& f = journal.files[i].relative;
    const fs::path target = root / f;
    if (aside[i] && ::rename(target.c_str(), journal.backup(root, i).c_str()) != 0)
      return "cannot write " + final_path(f).string() + ": " + reason(errno);
    if (::rename((staging / f).c_str(), target.c_str()) != 0) return "cannot write " + final_path(f).string() + ": " + reason(errno);
    touched.insert(target.parent_path());
    output_commit_step();
  }
  for (const auto& folder : touched)  // the renames on disk before the commit point
    if (const int e = sync_folder(folder)) return "cannot write the outputs in " + given.string() + ": " + reason(e);
  return {};
}

void OutputDir::Run::roll_back_and_fail(const OutputJournal& journal, const std::string& failure) {
  const fs::path hot = root / OutputJournal::kName;
  if (const int e = journal.roll_back(root); e != 0 || ::unlink(hot.c_str()) != 0) {
    release_staging();  // the journal and its backups stay for the next run to finish the roll-back
    fail(failure + "; restoring the earlier outputs failed too (" + reason(e ? e : errno) +
         "): the next run on this folder restores them");
  }
  if (const int e = sync_folder(root)) {
    release_staging();  // kept: should the journal come back after a power loss, its backups are needed
    fail(failure + "; the restored earlier outputs may not be on disk (" + reason(e) + ")");
  }
  fail(failure);
}

void OutputDir::Run::recover() {
  const fs::path hot = root / OutputJournal::kName;
  struct stat st {};
  if (!exists_no_follow(hot, st)) return;
  std::string text;
  if (S_ISREG(st.st_mode) && st.st_size <= (off_t{64} << 20)) {  // a journal names files: kilobytes
    std::ifstream in(hot, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const auto journal = OutputJournal::parse(text);
  if (!journal)
    fail("--out " + given.string() + ": " + OutputJournal::kName +
         " is not a journal propopt wrote whole; check the folder and remove the file by hand");
  if (const int e = journal->roll_back(root); e != 0 || ::unlink(hot.c_str()) != 0)
    fail("--out " + given.string() + ": cannot restore the outputs an interrupted commit replaced: " + reason(e ? e : errno));
  if (const int e = sync_folder(root)) fail("--out " + given.string() + ": " + reason(e));
  std::cerr << "propopt: --out " << propopt_common::printable(given.string())
            << ": an earlier run was killed while it replaced its outputs; its changes are undone\n";
}

fs::path OutputDir::Run::release_staging() noexcept {
  std::lock_guard lock(registry_mutex);
  fs::path released;
  released.swap(staging);
  return released;
}

// Not under registry_mutex: unregister() takes it.
void OutputDir::Run::close() noexcept {
  std::error_code ec;
  if (const fs::path released = release_staging(); !released.empty()) fs::remove_all(released, ec);
  for (auto it = created.rbegin(); it != created.rend(); ++it) ::rmdir(it->c_str());  // only if empty
  created.clear();
  quit_marks.clear();  // removed, or (after a commit) holding the result
  if (lock_fd >= 0) ::close(lock_fd);  // releases the lock
  lock_fd = -1;
  unregister(this);
}

OutputDir::OutputDir(fs::path dir) : dir_(std::move(dir)) {
  if (dir_.empty()) throw InputError("--out: the output folder must not be empty");
  run_ = covering(dir_, prefix_);
  if (run_) return;  // joins the open run
  auto run = std::make_shared<Run>();
  run->given = dir_;
  run->root = normalized(dir_);
  run->open();
  {
    std::lock_guard lock(registry_mutex);
    open_runs.push_back(run);
  }
  run_ = std::move(run);
  root_ = true;
}

OutputDir::~OutputDir() {
  if (root_ && !committed_) discard();
}

void OutputDir::write(const std::string& name, std::string_view contents) {
  if (committed_) throw std::logic_error("OutputDir::write after commit");
  check_relative(name);
  run_->write(prefix_ / name, contents);
}

void OutputDir::commit() {
  if (committed_) return;
  if (root_) run_->commit();
  committed_ = true;
}

void OutputDir::discard() noexcept {
  if (root_ && run_) run_->close();
}

fs::path OutputDir::staging_folder(const fs::path& final_folder) {
  fs::path relative;
  if (auto run = covering(final_folder, relative)) return run->folder(relative);
  return final_folder;
}

void OutputDir::write_file(const fs::path& final_path, std::string_view contents) {
  fs::path relative;
  if (auto run = covering(final_path.parent_path(), relative)) {
    run->write(relative / final_path.filename(), contents);
    return;
  }
  const fs::path folder = final_path.parent_path().empty() ? fs::path(".") : final_path.parent_path();
  const fs::path tmp = temporary_path(folder, final_path.filename().string());
  const QuitCleanup mark(QuitCleanup::file, fs::absolute(tmp));  // a forced quit leaves no temporary
  if (const int e = write_durably(tmp, contents)) {
    ::unlink(tmp.c_str());
    throw OutputError("cannot write " + final_path.string() + ": " + reason(e));
  }
  if (::rename(tmp.c_str(), final_path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw OutputError("cannot write " + final_path.string() + ": " + reason(e));
  }
  if (const int e = sync_folder(folder)) throw OutputError("cannot write " + final_path.string() + ": " + reason(e));
}

fs::path OutputDir::temporary_path(const fs::path& dir, const std::string& name) {
  return dir / (kTemporaryPrefix + std::to_string(::getpid()) + "." + std::to_string(counter++) + "." + name);
}

std::string OutputDir::write_failure(const fs::path& folder) {
  struct statvfs room {};
  if (::statvfs(folder.c_str(), &room) == 0 && (room.f_bavail == 0 || (room.f_files > 0 && room.f_favail == 0)))
    return reason(ENOSPC);  // no block or no inode left (f_files 0: a file system without an inode count)
  const fs::path probe = temporary_path(folder, "probe");
  const QuitCleanup mark(QuitCleanup::file, fs::absolute(probe));
  const int e = write_durably(probe, std::string(std::size_t{64} << 10, '\0'));
  ::unlink(probe.c_str());
  return e != 0 ? reason(e) : std::string();
}

void OutputDir::settle(const fs::path& temporary, const fs::path& final_path) {
  // In a run's staging the commit's syncfs makes it durable; elsewhere it is fsync'd here.
  bool staged = false;
  {
    const fs::path abs = normalized(final_path);
    std::lock_guard lock(registry_mutex);
    for (const auto& w : open_runs) {
      fs::path rel;
      if (auto r = w.lock(); r && !r->staging.empty() && inside(r->staging, abs, rel)) staged = true;
    }
  }
  const int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
  int e = fd < 0 ? errno : (staged || ::fsync(fd) == 0 ? 0 : errno);
  if (fd >= 0) ::close(fd);
  if (e == 0 && ::rename(temporary.c_str(), final_path.c_str()) != 0) e = errno;
  if (e == 0 && !staged) e = sync_folder(final_path.parent_path().empty() ? fs::path(".") : final_path.parent_path());
  if (e != 0) {
    ::unlink(temporary.c_str());
    throw OutputError("cannot write " + final_path.string() + ": " + reason(e));
  }
}

}  // namespace propopt
