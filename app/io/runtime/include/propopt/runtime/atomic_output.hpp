// The one writer of propopt's outputs: a run's files reach its --out folder all or nothing.
//
// The first OutputDir of a run on a folder (the root) opens the run's transaction on it:
//  - --out is created if missing (with the missing folders above it); an existing non-folder, a
//    folder that cannot be created or written is an OutputError naming the path and the reason;
//  - the folder itself is locked (flock on it, no lock file): a second run on a busy --out is
//    refused at once with an OutputError; the lock goes with the process;
//  - every file is written into a fresh staging folder inside --out (.propopt-staging.<pid>.<n>:
//    same file system, so the final renames are renames), each write checked to the last byte;
//    staging folders of a run that was killed are removed by the next run;
//  - commit() refuses a sub-folder of --out that is a symbolic link (nothing lands outside --out),
//    keeps every file it replaces as a hard link in the staging, writes the journal naming every
//    change (output_journal.hpp), makes all of it durable (one syncfs, cheaper than an fsync a
//    file), puts the journal in place, makes the folders and renames the staged files with
//    SIGINT/SIGTERM/SIGHUP blocked, fsyncs the folders, and removes the journal: that is the commit point. A
//    failing step, or the next run after a SIGKILL or power loss before that point, rolls back
//    from the journal, so --out holds the earlier set or the new one, never a mix (a file
//    written outside a run is fsync'd with its folder itself).
// Unwinding before commit() (an error, Interrupted after a signal) removes the staging and any
// folder the run created, so --out then holds exactly what it held before. Files in --out that
// the run does not write (your own, or an earlier run's that this run does not make) are left
// alone: propopt deletes nothing it cannot tell it wrote.
//
// An OutputDir made while a run is open on a folder that contains it (a study writing into
// --out/histories, the figures of a sweep inside a reproduction) joins that run: its files go
// into the same staging, and its commit() leaves the moving to the root.
//
//   propopt::OutputDir out(dir);          // locks dir, creates its staging
//   out.write("trace.csv", csv_text);     // to the staging folder
//   out.write("histories/a.csv", text);   // sub-folders are made as needed
//   out.commit();                         // the renames; nothing may be written afterwards
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace propopt {

class OutputDir {
 public:
  explicit OutputDir(std::filesystem::path dir);  // OutputError if dir cannot be used, or is busy
  ~OutputDir();  // an uncommitted root removes its staging and the folders it created
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  const std::filesystem::path& path() const { return dir_; }  // the final folder

  // Stages `name` (a relative path: no "..", not absolute) with `contents`; writing a name twice
  // replaces it. OutputError (the final path and the reason) on an I/O failure; Interrupted after
  // a signal.
  void write(const std::string& name, std::string_view contents);

  // Moves every staged file to its final name (the root; a joined OutputDir does nothing).
  void commit();

  // Removes the staged files now (the destructor of an uncommitted root does the same).
  void discard() noexcept;

  // Where files meant for the folder `final_folder` are made by another process (gnuplot): its
  // place in the staging of the open run that covers it (created), else final_folder itself.
  static std::filesystem::path staging_folder(const std::filesystem::path& final_folder);

  // Writes one file by its final path: staged in the open run that covers it, else written to a
  // temporary name beside it, fsync'd and renamed (OutputError on failure).
  static void write_file(const std::filesystem::path& final_path, std::string_view contents);

  // A hidden temporary name in `dir`, unique in the process and between processes (pid and a
  // counter): never moved into --out by commit().
  static std::filesystem::path temporary_path(const std::filesystem::path& dir, const std::string& name);

  // Makes a finished temporary (a file another process wrote) durable and renames it to `final_path`
  // in the same folder. OutputError on failure.
  static void settle(const std::filesystem::path& temporary, const std::filesystem::path& final_path);

  // Why a file another process wrote into `folder` (gnuplot's image) may have come out short: the
  // system's reason a write of 64 KiB there fails now ("No space left on device", a quota), or ""
  // when it succeeds. The probe file is removed again.
  static std::string write_failure(const std::filesystem::path& folder);

  struct Run;  // the transaction of one root (atomic_output.cpp)

 private:
  std::shared_ptr<Run> run_;
  std::filesystem::path dir_;     // as given (messages name it)
  std::filesystem::path prefix_;  // dir_ relative to the run's root ("" for the root)
  bool root_ = false;
  bool committed_ = false;
};

}  // namespace propopt
