// The commit journal of an --out folder (atomic_output.hpp): a rollback journal in SQLite's
// manner, so that a commit killed half-way (SIGKILL, power loss) is undone by the next run on the
// folder before it does anything else, and --out again holds exactly the earlier set.
//
// While `--out/.propopt-journal` exists the folder is mid-commit. It names the staging folder and
// every change the commit makes: the folders it creates and the files it renames into place, each
// marked whether it replaces an earlier file. The earlier file i is kept in the staging folder as
// `.propopt-backup/<i>` (a hard link made before the journal appears, or the file moved aside just
// before its rename where hard links are refused). Rolling back, in reverse order: a backup that
// is still there is renamed over its name again; a file that replaced nothing is removed; a
// created folder is removed when empty. Every step can be repeated, so a roll-back killed in turn
// is completed by the run after. The commit point is the removal of the journal.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace propopt {

struct OutputJournal {
  struct File {
    std::filesystem::path relative;  // inside --out
    bool replaces = false;           // an earlier file had that name
  };
  std::filesystem::path staging;               // the staging folder's name inside --out
  std::vector<std::filesystem::path> folders;  // created by the commit, parents first
  std::vector<File> files;                     // in the order of the renames

  static constexpr const char* kName = ".propopt-journal";
  static constexpr const char* kBackupFolder = ".propopt-backup";

  std::string text() const;  // length-prefixed names (a name may hold any byte but NUL)
  // The journal in `text`; nullopt if it is not one written whole by text().
  static std::optional<OutputJournal> parse(const std::string& text);

  // The backup of files[i] in the staging folder of `root`.
  std::filesystem::path backup(const std::filesystem::path& root, std::size_t i) const;

  // Undoes the journal's changes in `root` and makes that durable (fsync of the folders); the errno
  // of the first failure, 0 when done. The journal file itself is left to the caller.
  int roll_back(const std::filesystem::path& root) const;
};

// fsync of a folder: its entries (renames, links, removals) on disk. The errno, or 0.
int sync_folder(const std::filesystem::path& folder);

// Test seam: called after each step of a commit or roll-back that changes the disk, so a test
// can kill the process at every one of them (tests/io/commit_kill_test.cpp). Null in a run.
extern void (*output_commit_step_hook)();
inline void output_commit_step() {
  if (output_commit_step_hook) output_commit_step_hook();
}

}  // namespace propopt
