// SIGKILL at every step of a commit: a process killed after any step that changes the
// disk, and again after any step of the roll-back that follows, leaves --out, once the next run
// has opened it, holding the earlier set or the new one byte for byte, with nothing hidden left;
// never a mix (the protocol of app/io/runtime/include/propopt/runtime/output_journal.hpp). The steps are counted by the writer's
// test seam (propopt::output_commit_step_hook), in a forked child that raises SIGKILL at step n.
// The journal's text form: every name read back, a cut or damaged journal refused.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <vector>

#include "cli_run.hpp"  // legacy::TempDir
#include "fault_run.hpp"
#include "propopt/base/errors.hpp"
#include "propopt/runtime/atomic_output.hpp"
#include "propopt/runtime/output_journal.hpp"

namespace fs = std::filesystem;
using faults::Listing;

namespace {

int kill_at = 0;
int steps = 0;
void count_step() {
  if (++steps == kill_at) ::raise(SIGKILL);
}

// Runs `body` in a child killed at its step `n`; true if it was killed, false if it finished.
bool killed_at(int n, const std::function<void()>& body) {
  const pid_t child = ::fork();
  if (child == 0) {
    kill_at = n;
    steps = 0;
    propopt::output_commit_step_hook = count_step;
    try {
      body();
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) return true;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
  return false;
}

// The earlier set: two propopt files and one of the user's.
void write_earlier_set(const fs::path& out) {
  fs::remove_all(out);
  propopt::OutputDir dir(out);
  dir.write("a.txt", "old a");
  dir.write("sub/b.txt", "old b");
  dir.commit();
  std::ofstream(out / "keep.txt") << "the user's";
}

// The new set replaces both files and adds one in a new folder and one beside them.
void commit_new_set(const fs::path& out) {
  propopt::OutputDir dir(out);
  dir.write("a.txt", "new a");
  dir.write("sub/b.txt", "new b");
  dir.write("sub/deeper/c.txt", "new c");
  dir.write("d.txt", "new d");
  dir.commit();
}

Listing visible(const Listing& l) {
  Listing v;
  for (const auto& [name, contents] : l)
    if (name.front() != '.') v[name] = contents;
  return v;
}

// What the next run sees and leaves: it opens --out (the roll-back), then writes nothing.
void next_run_opens(const fs::path& out) { propopt::OutputDir dir(out); }

struct Sets {
  Listing earlier, fresh;
};

Sets both_sets(const fs::path& out) {
  Sets s;
  write_earlier_set(out);
  s.earlier = faults::listing(out);
  commit_new_set(out);
  s.fresh = faults::listing(out);
  return s;
}

}  // namespace

TEST(CommitKilled, AtEveryStepTheNextRunFindsTheEarlierSetOrTheNewOne) {
  const legacy::TempDir tmp("commit-kill");
  const fs::path out = tmp / "out";
  const Sets sets = both_sets(out);
  ASSERT_NE(sets.earlier, sets.fresh);
  bool committed = false;
  int n = 1;
  for (;; ++n) {
    write_earlier_set(out);
    if (!killed_at(n, [&] { commit_new_set(out); })) break;
    const Listing left = faults::listing(out);
    // Right after the kill: either set as it is, or a mix that the journal marks.
    if (visible(left) != sets.earlier && visible(left) != sets.fresh) {
      EXPECT_TRUE(left.count(propopt::OutputJournal::kName)) << "step " << n << ": a mix without a journal";
    }
    next_run_opens(out);
    const Listing after = faults::listing(out);
    if (after == sets.fresh) {
      committed = true;
    } else {
      EXPECT_FALSE(committed) << "step " << n << ": back to the earlier set after the commit point";
      EXPECT_EQ(after, sets.earlier) << "step " << n;
    }
  }
  EXPECT_GE(n, 12);  // the four backups, journal, folders, renames, commit point: every one was hit
  EXPECT_TRUE(committed);
  EXPECT_EQ(faults::listing(out), sets.fresh);  // the commit that was not killed
}

// The roll-back itself killed at each of its steps, after a commit killed at its first step with
// the journal in place (nothing moved yet) and at its last (every file moved): the run after it
// completes the roll-back.
TEST(CommitKilled, ARollBackKilledAtEveryStepIsCompletedByTheRunAfter) {
  const legacy::TempDir tmp("commit-kill-rollback");
  const fs::path out = tmp / "out";
  const Sets sets = both_sets(out);
  std::vector<int> hot;  // the commit steps after which the journal is in place
  for (int n = 1;; ++n) {
    write_earlier_set(out);
    if (!killed_at(n, [&] { commit_new_set(out); })) break;
    if (fs::exists(out / propopt::OutputJournal::kName)) hot.push_back(n);
  }
  ASSERT_GE(hot.size(), 5u);  // the folders and the four renames
  int rollbacks = 0;
  for (const int n : {hot.front(), hot.back()})
    for (int m = 1;; ++m) {
      write_earlier_set(out);
      ASSERT_TRUE(killed_at(n, [&] { commit_new_set(out); }));
      const bool killed = killed_at(m, [&] { next_run_opens(out); });
      next_run_opens(out);
      EXPECT_EQ(faults::listing(out), sets.earlier) << "commit step " << n << ", roll-back step " << m;
      ++rollbacks;
      if (!killed) break;
    }
  EXPECT_GE(rollbacks, 8);
}

// The journal's text form keeps any name (a newline or a space in it) and refuses a cut one.
TEST(CommitJournal, ReadsBackEveryNameAndRefusesACutJournal) {
  propopt::OutputJournal j;
  j.staging = ".propopt-staging.1.0";
  j.folders = {"histories", "odd\nname"};
  j.files = {{"histories/a b.csv", true}, {"odd\nname/c.txt", false}};
  const std::string text = j.text();
  const auto back = propopt::OutputJournal::parse(text);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->text(), text);
  for (std::size_t cut = 0; cut < text.size(); ++cut) EXPECT_FALSE(propopt::OutputJournal::parse(text.substr(0, cut))) << cut;
  propopt::OutputJournal outside = j;
  outside.files.push_back({"../escape.txt", false});
  EXPECT_FALSE(propopt::OutputJournal::parse(outside.text()));  // never a name outside --out
}

// A journal that is not one propopt wrote whole is refused (exit 4), the folder left as it is.
TEST(CommitJournal, ADamagedJournalIsAnOutputErrorAndNothingIsTouched) {
  const legacy::TempDir tmp("commit-journal-damaged");
  std::ofstream(tmp / propopt::OutputJournal::kName) << "propopt-journal 1\nS 3 abc\nF 1 5 a.txt";
  std::ofstream(tmp / "a.txt") << "the user's";
  const Listing before = faults::listing(tmp.path());
  try {
    propopt::OutputDir out(tmp.path());
    FAIL() << "no error";
  } catch (const propopt::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(".propopt-journal is not a journal propopt wrote whole"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(faults::listing(tmp.path()), before);
}
