// OutputDir: outputs appear only on commit(); an unwound, uncommitted folder leaves nothing.
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "atomic_output.hpp"
#include "cli_run.hpp"
#include "legacy_reference.hpp"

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

TEST(OutputDir, RejectsNamesWithFolders) {
  legacy::TempDir tmp("outdir");
  propopt::OutputDir out(tmp.path());
  EXPECT_THROW(out.write("../escape.txt", "x"), std::invalid_argument);
}

}  // namespace

// A file another process wrote at the temporary name (gnuplot's image) is renamed like a written one.
TEST(OutputDir, AnAdoptedFileAppearsOnCommitAndGoesIfUncommitted) {
  legacy::TempDir tmp("outdir");
  { std::ofstream(propopt::OutputDir::temporary_path(tmp.path(), "image.png")) << "drawn"; }
  {
    propopt::OutputDir out(tmp.path());
    out.adopt("image.png");
    EXPECT_FALSE(std::filesystem::exists(tmp / "image.png"));
    out.commit();
  }
  EXPECT_EQ(legacy::read_text(tmp / "image.png"), "drawn");
  { std::ofstream(propopt::OutputDir::temporary_path(tmp.path(), "other.png")) << "half"; }
  {
    propopt::OutputDir out(tmp.path());
    out.adopt("other.png");
  }
  EXPECT_EQ(entries(tmp.path()), 1u);  // the uncommitted one is removed
  propopt::OutputDir out(tmp.path());
  EXPECT_THROW(out.adopt("missing.png"), std::runtime_error);
}
