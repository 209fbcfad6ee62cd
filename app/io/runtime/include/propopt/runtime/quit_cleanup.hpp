// What a forced quit (a second Ctrl-C, interrupt.hpp) must undo before the process ends at once:
// a fixed-size registry of the paths a run has put on disk but not yet committed (its staging
// folder, the folders it created for --out, a temporary beside a file) and of the child processes
// it waits for (gnuplot). The signal handler cannot allocate, lock or unwind, so the registry is
// plain arrays of characters filled before the path exists and read with only async-signal-safe
// calls (rename, openat, getdents64, unlinkat, rmdir, unlink, kill).
//
//   QuitCleanup staging(QuitCleanup::tree, path);   // registered for its lifetime
//   ... a forced quit now removes path and everything in it ...
//   staging.release();                              // committed (or removed normally)
#pragma once

#include <sys/types.h>

#include <filesystem>

namespace propopt {

class QuitCleanup {
 public:
  enum Kind {
    tree,    // a folder and everything in it (a staging folder)
    folder,  // an empty folder the run created (rmdir: only if it is still empty)
    file,    // one file (a temporary)
  };
  // Registers `path` (absolute, or relative to the working folder, which a run never changes).
  // When all slots are taken (never in a run: a few are used) or the path is too long, nothing is
  // registered and a forced quit leaves the path for the next run's clean-up.
  QuitCleanup(Kind kind, const std::filesystem::path& path) noexcept;
  ~QuitCleanup() { release(); }
  QuitCleanup(const QuitCleanup&) = delete;
  QuitCleanup& operator=(const QuitCleanup&) = delete;
  void release() noexcept;

 private:
  int slot_ = -1;
};

// A child process to kill (SIGKILL) on a forced quit, for the lifetime of the object.
class QuitKillsChild {
 public:
  explicit QuitKillsChild(pid_t pid) noexcept;
  ~QuitKillsChild();
  QuitKillsChild(const QuitKillsChild&) = delete;
  QuitKillsChild& operator=(const QuitKillsChild&) = delete;

 private:
  int slot_ = -1;
};

// Async-signal-safe: kills the registered children, then removes the registered files and trees,
// then the registered folders, newest first (so --out created by the run goes after its staging).
void run_quit_cleanup() noexcept;

}  // namespace propopt
