// `propopt study search` through the real executable, on a small space (Table 1 on a coarse line,
// 6 combinations, about a second): bad SPACE.json is exit 2 with the field named and nothing
// written; a search killed part-way (SIGKILL, once its journal holds a record) and resumed with
// another thread count writes the bytes of an uninterrupted one-thread search, recomputing only the
// combinations missing from the journal; combinations that share their analysis write the bytes of
// separate ones.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

int lines_in(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) ++n;
  return n;
}

constexpr const char* kSmallSpace = R"({"settings": {"laminate.order": ["outer_first", "midplane_first"],
  "propeller.datum_offset_deg": [-2.0, 0.0, 2.0]}, "tables": [1]})";
constexpr const char* kCheap = " --grid 5 --line 7 --null-draws 2 --no-figures --quiet";

// `study search --space TMP/space.json --out TMP/out`, cheap; its exit code, its output in *out.
int run_cheap_search(const fs::path& tmp, std::string* out) {
  return run_propopt("study search --space " + legacy::quoted(tmp / "space.json") + " --out " + legacy::quoted(tmp / "out") +
                         kCheap,
                     out);
}

TEST(StudySearchCli, BadSpaceIsBadInputAndWritesNothing) {
  const legacy::TempDir tmp("search-bad");
  write(tmp / "space.json", R"({"settings": {"operating.rpm": [1000, -1]}})");
  std::string out;
  EXPECT_EQ(run_cheap_search(tmp.path(), &out), 2) << out;
  EXPECT_NE(out.find("SPACE.json: settings.operating.rpm[1]: "), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(tmp / "out"));
  EXPECT_FALSE(fs::exists(tmp / "out.journal"));
}

// --space goes through the strict reader of every input file: a folder is refused by name, exit 2.
TEST(StudySearchCli, AFolderAsSpaceIsBadInput) {
  const legacy::TempDir tmp("search-folder");
  fs::create_directories(tmp / "space.json");
  std::string out;
  EXPECT_EQ(run_cheap_search(tmp.path(), &out), 2) << out;
  EXPECT_NE(out.find("is a folder, not a file"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(tmp / "out"));
}

// The child `propopt study search ...`; returns its pid.
pid_t start_search(const std::string& args) {
  const std::string command = std::string("cd ") + legacy::quoted(PROPOPT_SOURCE_DIR) + " && exec " +
                              legacy::quoted(PROPOPT_BINARY) + " " + args + " >/dev/null 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

TEST(StudySearchCli, KilledAndResumedWritesTheBytesOfAnUninterruptedSearch) {
  const legacy::TempDir tmp("search-resume");
  write(tmp / "space.json", kSmallSpace);
  const std::string space = " --space " + legacy::quoted(tmp / "space.json");
  std::string out;
  ASSERT_EQ(run_propopt("study search" + space + " --threads 1 --out " + legacy::quoted(tmp / "whole") + kCheap, &out), 0)
      << out;
  EXPECT_TRUE(fs::exists(tmp / "whole.journal" / "rank-0.jsonl"));  // kept: the records DIR was written from

  // Killed once the journal holds its first record (line 2 after the header).
  const pid_t pid = start_search("study search" + space + " --threads 1 --out " + legacy::quoted(tmp / "cut") + kCheap);
  const fs::path journal = tmp / "cut.journal" / "rank-0.jsonl";
  for (int i = 0; i < 3000 && lines_in(journal) < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the search ended before it was killed";
  const int kept = lines_in(journal) - 1;
  ASSERT_GE(kept, 1);
  ASSERT_LT(kept, 6);
  EXPECT_FALSE(fs::exists(tmp / "cut" / "search.csv"));  // nothing reaches DIR before the end
  // A line cut short by the kill is ignored.
  std::ofstream(journal, std::ios::app) << R"({"combination": 5, "settings": "laminate.ord)";

  // Without --resume the journal is not overwritten.
  EXPECT_EQ(run_propopt("study search" + space + " --out " + legacy::quoted(tmp / "cut") + kCheap, &out), 2) << out;
  EXPECT_NE(out.find("pass --resume"), std::string::npos) << out;

  const std::string resume = "study search" + space + " --threads 2 --resume --out " + legacy::quoted(tmp / "cut") +
                             " --grid 5 --line 7 --null-draws 2 --no-figures";
  ASSERT_EQ(run_propopt(resume, &out), 0) << out;
  EXPECT_NE(out.find("6 combinations, " + std::to_string(kept) + " from the journal, " + std::to_string(6 - kept) +
                     " to run here"),
            std::string::npos)
      << out;
  for (const std::string f : {"search.csv", "search.md"}) {
    EXPECT_FALSE(read(tmp / "whole" / f).empty()) << f;
    EXPECT_EQ(read(tmp / "cut" / f), read(tmp / "whole" / f)) << f;
  }
  EXPECT_EQ(lines_in(tmp / "whole" / "search.csv"), 7);  // header + 6 combinations
}

// A journal of other inputs (here another --null-draws) is refused, not mixed in.
TEST(StudySearchCli, AJournalOfOtherInputsIsNotResumed) {
  const legacy::TempDir tmp("search-other");
  write(tmp / "space.json", R"({"settings": {"laminate.order": ["outer_first"]}, "tables": [1]})");
  fs::create_directories(tmp / "out.journal");
  write(tmp / "out.journal" / "rank-0.jsonl", R"({"journal": "propopt study search journal", "fingerprint": "0"})"
                                              "\n");
  std::string out;
  EXPECT_EQ(run_propopt("study search --resume --space " + legacy::quoted(tmp / "space.json") + " --out " +
                            legacy::quoted(tmp / "out") + kCheap,
                        &out),
            2)
      << out;
  EXPECT_NE(out.find("is the journal of another search"), std::string::npos) << out;
}

// Combinations that differ only in CONMIN's controls have one analysis: the metal fit, the fitted
// case's coupled analysis and its memo are built once and shared (app/studies/include/propopt/studies/search/search_reuse.hpp).
// Shared on two threads, or each combination alone on one (--no-reuse), the bytes are the same; the
// shared run says how many combinations took another's analysis (2 keys x 2 DELFUN levels: 2).
TEST(StudySearchCli, SharedAnalysesWriteTheBytesOfSeparateOnes) {
  const legacy::TempDir tmp("search-reuse");
  write(tmp / "space.json", R"({"settings": {"laminate.order": ["outer_first", "midplane_first"],
    "optimization.conmin.DELFUN": [0.001, 0.0001]},
    "fit": [{"settings": ["propeller.chord_scale", "airfoil.cd_scale"], "targets": "metal"}], "tables": [1]})");
  const std::string space = "study search --space " + legacy::quoted(tmp / "space.json");
  std::string shared, alone;
  ASSERT_EQ(run_propopt(space + " --threads 2 --out " + legacy::quoted(tmp / "shared") + kCheap, &shared), 0) << shared;
  ASSERT_EQ(run_propopt(space + " --threads 1 --no-reuse --out " + legacy::quoted(tmp / "alone") + kCheap, &alone), 0) << alone;
  EXPECT_NE(shared.find("2 of them on the fits and analyses of another"), std::string::npos) << shared;
  EXPECT_EQ(alone.find("on the fits and analyses of another"), std::string::npos) << alone;
  for (const std::string f : {"search.csv", "search.md"}) {
    EXPECT_FALSE(read(tmp / "alone" / f).empty()) << f;
    EXPECT_EQ(read(tmp / "shared" / f), read(tmp / "alone" / f)) << f;
  }
  EXPECT_EQ(lines_in(tmp / "alone" / "search.csv"), 5);  // header + 4 combinations
}

}  // namespace
