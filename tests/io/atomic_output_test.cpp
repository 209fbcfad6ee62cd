// OutputDir: outputs appear only on commit(); an unwound, uncommitted folder leaves nothing.
#include <gtest/gtest.h>

#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "cli_run.hpp"
#include "legacy_reference.hpp"
#include "propopt/base/errors.hpp"
#include "propopt/runtime/atomic_output.hpp"

namespace {

std::size_t entries(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(OutputDir, FilesAppearOnlyOnCommit) {
  legacy::TempDir tmp("outdir");
  const auto dir = tmp / "run";
  propopt::OutputDir out(dir);
  out.write("a.txt", "first");
  out.write("b.txt", "second");
  EXPECT_FALSE(std::filesystem::exists(dir / "a.txt"));
  out.write("a.txt", "replaced");
  out.commit();
  EXPECT_EQ(legacy::read_text(dir / "a.txt"), "replaced");
  EXPECT_EQ(legacy::read_text(dir / "b.txt"), "second");
  EXPECT_EQ(entries(dir), 2u);  // no temporaries left
}

TEST(OutputDir, AnExceptionBeforeCommitLeavesNoFileAndNoNewFolder) {
  legacy::TempDir tmp("outdir");
  const auto dir = tmp / "run";
  try {
    propopt::OutputDir out(dir);
    out.write("trace.csv", "half");
    throw std::runtime_error("analysis failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(OutputDir, AnExistingFolderKeepsItsFilesWhenARunFails) {
  legacy::TempDir tmp("outdir");
  { std::ofstream(tmp / "old.txt") << "kept"; }
  {
    propopt::OutputDir out(tmp.path());
    out.write("old.txt", "new");
  }
  EXPECT_EQ(legacy::read_text(tmp / "old.txt"), "kept");
  EXPECT_EQ(entries(tmp.path()), 1u);
}

TEST(OutputDir, AcceptsSubFoldersButNoNameLeavingTheFolder) {
  legacy::TempDir tmp("outdir");
  propopt::OutputDir out(tmp.path());
  EXPECT_THROW(out.write("../escape.txt", "x"), std::invalid_argument);
  EXPECT_THROW(out.write("/etc/escape.txt", "x"), std::invalid_argument);
  out.write("histories/a.csv", "rows");
  EXPECT_FALSE(std::filesystem::exists(tmp / "histories"));  // made in the staging, not yet in place
  out.commit();
  EXPECT_EQ(legacy::read_text(tmp / "histories" / "a.csv"), "rows");
}

// The staging folder is the only new entry while a run is open, and it goes at commit.
TEST(OutputDir, StagesInOneHiddenFolderInsideTheOutputFolder) {
  legacy::TempDir tmp("outdir");
  propopt::OutputDir out(tmp.path());
  out.write("a.txt", "x");
  ASSERT_EQ(entries(tmp.path()), 1u);
  const auto staging = std::filesystem::directory_iterator(tmp.path())->path();
  EXPECT_EQ(staging.filename().string().rfind(".propopt-staging.", 0), 0u) << staging;
  EXPECT_EQ(propopt::OutputDir::staging_folder(tmp.path()), staging);
  out.commit();
  EXPECT_FALSE(std::filesystem::exists(staging));
  EXPECT_EQ(entries(tmp.path()), 1u);
}

// A writer handed a folder inside the open run (a sweep inside a reproduction) joins it: its
// files appear with the run's, at the run's commit, not at its own.
TEST(OutputDir, AnOutputDirInsideAnOpenRunJoinsIt) {
  legacy::TempDir tmp("outdir");
  propopt::OutputDir run(tmp.path());
  {
    propopt::OutputDir inner(tmp / "calibrated");
    inner.write("sweep.csv", "rows");
    inner.commit();
  }
  propopt::OutputDir::write_file(tmp / "calibrated" / "fig.gp", "plot x");
  EXPECT_FALSE(std::filesystem::exists(tmp / "calibrated"));
  run.commit();
  EXPECT_EQ(legacy::read_text(tmp / "calibrated" / "sweep.csv"), "rows");
  EXPECT_EQ(legacy::read_text(tmp / "calibrated" / "fig.gp"), "plot x");
}

// Nothing of the earlier run is lost when this one fails; what this one does not write stays.
TEST(OutputDir, ARerunReplacesItsFilesAndLeavesTheOthers) {
  legacy::TempDir tmp("outdir");
  { std::ofstream(tmp / "a.txt") << "old a"; }
  { std::ofstream(tmp / "notes.txt") << "the user's"; }
  propopt::OutputDir out(tmp.path());
  out.write("a.txt", "new a");
  out.write("b.txt", "new b");
  out.commit();
  EXPECT_EQ(legacy::read_text(tmp / "a.txt"), "new a");
  EXPECT_EQ(legacy::read_text(tmp / "b.txt"), "new b");
  EXPECT_EQ(legacy::read_text(tmp / "notes.txt"), "the user's");
  EXPECT_EQ(entries(tmp.path()), 3u);
}

TEST(OutputDir, AFileGivenAsTheFolderIsAnOutputErrorNamingIt) {
  legacy::TempDir tmp("outdir");
  { std::ofstream(tmp / "plain") << "x"; }
  try {
    propopt::OutputDir out(tmp / "plain");
    FAIL() << "no error";
  } catch (const propopt::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find((tmp / "plain").string() + ": exists and is not a folder"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(propopt::OutputDir((tmp / "plain") / "sub"), propopt::OutputError);
  EXPECT_EQ(entries(tmp.path()), 1u);
}

// A rename that fails after others (here into a read-only mount inside --out) undoes them: the
// file it had replaced is back, the new one gone (skipped where a tmpfs cannot be mounted).
TEST(OutputDir, ARenameThatFailsHalfWayRestoresEveryFileItHadReplaced) {
  legacy::TempDir tmp("outdir");
  { std::ofstream(tmp / "a.txt") << "old a"; }
  std::filesystem::create_directories(tmp / "sub");
  if (::mount("tmpfs", (tmp / "sub").c_str(), "tmpfs", MS_RDONLY, "size=16k") != 0) GTEST_SKIP() << "cannot mount a tmpfs";
  struct Unmount {
    std::filesystem::path p;
    ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
  } unmount{tmp / "sub"};
  propopt::OutputDir out(tmp.path());
  out.write("a.txt", "new a");      // renamed first (the renames go in name order)
  out.write("sub/b.txt", "new b");  // then fails: another, read-only file system
  try {
    out.commit();
    FAIL() << "no error";
  } catch (const propopt::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write " + (tmp / "sub" / "b.txt").string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(legacy::read_text(tmp / "a.txt"), "old a");
  EXPECT_EQ(entries(tmp.path()), 2u);  // a.txt and sub: no staging left
  EXPECT_EQ(entries(tmp / "sub"), 0u);
}

// A sub-folder of --out that is a symbolic link (X/histories -> elsewhere) would carry files out
// of --out: the commit refuses it (an OutputError naming it), writes nothing, keeps the link.
TEST(OutputDir, ALinkedSubFolderIsRefusedAndNothingLandsOutsideTheFolder) {
  legacy::TempDir tmp("outdir");
  std::filesystem::create_directories(tmp / "elsewhere");
  std::filesystem::create_directories(tmp / "out");
  std::filesystem::create_directory_symlink(tmp / "elsewhere", tmp / "out" / "histories");
  propopt::OutputDir out(tmp / "out");
  out.write("result.json", "{}");
  out.write("histories/a.csv", "x");
  try {
    out.commit();
    FAIL() << "no error";
  } catch (const propopt::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write in " + (tmp / "out" / "histories").string() +
                                         ": it is a symbolic link"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(entries(tmp / "elsewhere"), 0u);
  EXPECT_EQ(entries(tmp / "out"), 1u);  // the link only: no result.json, no staging
  EXPECT_TRUE(std::filesystem::is_symlink(tmp / "out" / "histories"));
}

// The folder's lock: a second transaction on it (another process in practice) is refused.
TEST(OutputDir, ABusyFolderIsRefusedUntilTheRunEnds) {
  legacy::TempDir tmp("outdir");
  const pid_t child = ::fork();
  if (child == 0) {  // holds the folder for a moment
    propopt::OutputDir out(tmp.path());
    { std::ofstream(tmp.path().string() + ".held") << "1"; }
    ::usleep(500000);
    ::_exit(0);
  }
  while (!std::filesystem::exists(tmp.path().string() + ".held")) ::usleep(1000);
  EXPECT_THROW(propopt::OutputDir out(tmp.path()), propopt::OutputError);
  int status = 0;
  ::waitpid(child, &status, 0);
  std::filesystem::remove(tmp.path().string() + ".held");
  propopt::OutputDir out(tmp.path());  // free again: the lock went with the process
  out.write("a.txt", "x");
  out.commit();
  EXPECT_EQ(entries(tmp.path()), 1u);  // the child's staging was removed
}

}  // namespace

// A file another process wrote (gnuplot's image) at a temporary name is settled under its name.
TEST(OutputDir, ASettledTemporaryTakesItsFinalName) {
  legacy::TempDir tmp("outdir");
  const auto t = propopt::OutputDir::temporary_path(tmp.path(), "image.png");
  EXPECT_NE(t, propopt::OutputDir::temporary_path(tmp.path(), "image.png"));  // unique names
  { std::ofstream(t) << "drawn"; }
  propopt::OutputDir::settle(t, tmp / "image.png");
  EXPECT_EQ(legacy::read_text(tmp / "image.png"), "drawn");
  EXPECT_EQ(entries(tmp.path()), 1u);
  EXPECT_THROW(propopt::OutputDir::settle(tmp / "missing", tmp / "m.png"), propopt::OutputError);
}
