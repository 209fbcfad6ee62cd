// Fault injection on the real executable: every output fault is exit 4 with a message
// naming the path and the reason, the same words from every subcommand; a signal is exit 128+N;
// and after any of them --out holds exactly what it held before (nothing new, no temporary), or,
// when the run finished first, the complete new result.
#include <gtest/gtest.h>

#include <signal.h>
#include <grp.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "cli_run.hpp"  // legacy::TempDir
#include "fault_run.hpp"

namespace fs = std::filesystem;
using faults::Listing;

namespace {

// Small, fast runs (about a second): 7 laminates at one operating point and its three figures;
// the one-variable table with its landscapes drawn.
std::vector<std::string> sweep(const fs::path& out, const std::string& theta = "-90:90:30") {
  return {"sweep", "--theta", theta, "--J", "0.5", "--beta75", "15", "--quiet", "--out", out.string()};
}
std::vector<std::string> reproduce(const fs::path& out) {
  return {"reproduce", "--variants", "proxy", "--tables", "1",     "--no-sweep",
          "--grid",    "7",         "--no-constrained",  "--quiet", "--out",      out.string()};
}

// One run of every subcommand that writes, each as fast as it can be.
std::vector<std::vector<std::string>> every_subcommand(const fs::path& out) {
  const std::string o = out.string();
  return {{"conmin", "reference/examples/tp37.json", "--out", o},
          {"plate", "reference/fe-benchmarks/plate-example.json", "--out", o},
          {"bem", "reference/cases/proxy_5868-9_beta15.json", "--no-plot", "--out", o},
          {"analyze", "--out", o},
          sweep(out),
          {"optimize", "--objective", "max-CT", "--laminate", "[0/90/theta]s", "--J", "0.8", "--beta75", "25", "--out", o},
          reproduce(out),
          {"study", "sensitivity", "--settings", "rpm", "--quiet", "--out", o}};
}

std::string contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos ? std::string() : "\"" + part + "\" not in:\n" + text;
}

std::set<std::string> names(const Listing& l) {
  std::set<std::string> s;
  for (const auto& [name, contents] : l) s.insert(name);
  return s;
}

// The file set a complete run of `args` (with --out last) writes into a fresh folder.
std::set<std::string> complete_set(std::vector<std::string> args) {
  const legacy::TempDir tmp("fault-reference");
  args.back() = (tmp / "out").string();
  EXPECT_EQ(faults::run(args), 0);
  return names(faults::listing(tmp / "out"));
}

// A folder that already holds an earlier, different run and a file of the user's.
void earlier_run(const fs::path& out) {
  ASSERT_EQ(faults::run(sweep(out, "-90:90:45")), 0);
  std::ofstream(out / "notes.txt") << "the user's own file";
}

}  // namespace

// --out names a file: refused before anything is computed, in the same words by every subcommand.
TEST(OutputFaults, EverySubcommandRefusesAFileAsItsFolderInTheSameWords) {
  const legacy::TempDir tmp("fault-file");
  const fs::path out = tmp / "plain";
  std::ofstream(out) << "not a folder";
  const Listing before = faults::listing(tmp.path());
  for (const auto& args : every_subcommand(out)) {
    std::string output;
    EXPECT_EQ(faults::run(args, &output), 4) << args[0] << ": " << output;
    EXPECT_EQ(contains(output, "propopt: output failed: --out " + out.string() + ": exists and is not a folder"), "")
        << args[0];
    EXPECT_EQ(faults::listing(tmp.path()), before) << args[0];
  }
}

// A folder that cannot be created (its parent is a file; root is not stopped by permissions, so
// a path whose parent is a regular file and one under /proc stand for an unwritable place).
TEST(OutputFaults, EverySubcommandRefusesAFolderThatCannotBeCreated) {
  const legacy::TempDir tmp("fault-parent");
  std::ofstream(tmp / "plain") << "not a folder";
  const fs::path out = tmp / "plain" / "out";
  const Listing before = faults::listing(tmp.path());
  for (const auto& args : every_subcommand(out)) {
    std::string output;
    EXPECT_EQ(faults::run(args, &output), 4) << args[0] << ": " << output;
    EXPECT_EQ(contains(output, "propopt: output failed: --out " + out.string() + ": cannot create the folder " +
                                   out.string() + ": Not a directory"),
              "")
        << args[0];
    EXPECT_EQ(faults::listing(tmp.path()), before) << args[0];
  }
  std::string output;
  EXPECT_EQ(faults::run({"analyze", "--out", "/proc/propopt-fault-test/out"}, &output), 4) << output;
  EXPECT_EQ(contains(output, "propopt: output failed: --out /proc/propopt-fault-test/out: cannot create the folder /proc/propopt-fault-test"), "");
  EXPECT_FALSE(fs::exists("/proc/propopt-fault-test"));
}

namespace {

// Whether user nobody (65534) can run propopt with its data: every folder above the executable
// and the source tree lets others through (a clone under a 0700 home or `mktemp -d` does not).
bool nobody_can_run_propopt() {
  const pid_t child = ::fork();
  if (child == 0) {
    if (::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(2);
    const fs::path data = fs::path(PROPOPT_SOURCE_DIR) / "reference" / "cases" / "default.json";
    ::_exit(::access(PROPOPT_BINARY, X_OK) == 0 && ::access(data.c_str(), R_OK) == 0 ? 0 : 1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

// A folder the user may not write in (EACCES): run as nobody when the tests run as root (root is
// not stopped by permissions), else the folder is made read-only for its owner. Skipped, with
// its reason, as root in a checkout nobody cannot enter.
TEST(OutputFaults, AFolderWithoutWritePermissionIsAnOutputError) {
  if (::geteuid() == 0 && !nobody_can_run_propopt())
    GTEST_SKIP() << "user nobody cannot reach " << PROPOPT_BINARY << " and the source tree (a folder above them "
                 << "lets no other user through, e.g. a clone under a 0700 home or mktemp -d), and root is not "
                 << "stopped by permissions";
  const legacy::TempDir tmp("fault-eacces");
  const fs::path locked = tmp / "locked";
  fs::create_directories(locked);
  std::ofstream(locked / "result.json") << "an earlier result";
  const bool root = ::geteuid() == 0;
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                              fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  const Listing before = faults::listing(tmp.path());
  std::string output;
  EXPECT_EQ(faults::run({"analyze", "--out", locked.string()}, &output, RLIM_INFINITY, root), 4) << output;
  EXPECT_EQ(contains(output, "propopt: output failed: --out " + locked.string() + ": cannot write in the folder: Permission denied"), "");
  EXPECT_EQ(faults::run({"analyze", "--out", (locked / "new").string()}, &output, RLIM_INFINITY, root), 4) << output;
  EXPECT_EQ(contains(output, "cannot create the folder " + (locked / "new").string() + ": Permission denied"), "");
  fs::permissions(locked, fs::perms::owner_all);  // so that the folder can be removed
  EXPECT_EQ(faults::listing(tmp.path()), before);
}

// RLIMIT_FSIZE below the size of result.json: the write fails with EFBIG (SIGXFSZ is ignored, so
// the process is not killed with its temporaries in place), exit 4 naming the file.
TEST(OutputFaults, AWriteOverTheFileSizeLimitIsAnOutputErrorAndLeavesNothing) {
  const legacy::TempDir tmp("fault-fsize");
  const fs::path fresh = tmp / "fresh";
  std::string output;
  EXPECT_EQ(faults::run({"analyze", "--out", fresh.string()}, &output, 2000), 4) << output;
  EXPECT_EQ(contains(output, "propopt: output failed: cannot write " + fresh.string() + "/result.json: File too large"), "");
  EXPECT_FALSE(fs::exists(fresh));  // the folder it made is gone again

  // Into an earlier run's folder: the figures are over the limit (gnuplot is killed by SIGXFSZ,
  // a failed figure is an error); sweep.csv of the earlier run stays as it was.
  const fs::path old = tmp / "old";
  earlier_run(old);
  const Listing before = faults::listing(old);
  EXPECT_EQ(faults::run(sweep(old), &output, 8000), 4) << output;
  EXPECT_EQ(contains(output, "propopt: output failed: cannot draw " + old.string() + "/fig5_CT.png"), "");
  EXPECT_EQ(faults::listing(old), before);
}

// A tmpfs of 64 KiB mounted at `dir` for one test and unmounted after it; `mounted` is false
// where mounting is not permitted (the test then skips).
struct SmallTmpfs {
  explicit SmallTmpfs(fs::path dir) : path(std::move(dir)) {
    fs::create_directories(path);
    mounted = ::mount("tmpfs", path.c_str(), "tmpfs", 0, "size=64k") == 0;
  }
  ~SmallTmpfs() {
    if (mounted) ::umount2(path.c_str(), MNT_DETACH);
  }
  SmallTmpfs(const SmallTmpfs&) = delete;
  SmallTmpfs& operator=(const SmallTmpfs&) = delete;
  fs::path path;
  bool mounted = false;
};

// A small full file system (tmpfs of 64 KiB; skipped where mounting is not permitted): one page
// left for result.json (5.5 KB), then none for the figures.
TEST(OutputFaults, AFullFileSystemIsAnOutputErrorAndLeavesNothing) {
  const legacy::TempDir tmp("fault-full");
  const SmallTmpfs small(tmp / "mnt");
  if (!small.mounted) GTEST_SKIP() << "cannot mount a tmpfs here";
  const fs::path& mnt = small.path;
  std::ofstream(mnt / "filler") << std::string(60 * 1024, 'x');
  const Listing before = faults::listing(mnt);
  const fs::path out = mnt / "out";
  std::string output;
  EXPECT_EQ(faults::run({"analyze", "--out", out.string()}, &output), 4) << output;
  EXPECT_EQ(contains(output, "propopt: output failed: cannot write " + out.string() + "/result.json: No space left on device"), "");
  EXPECT_EQ(faults::listing(mnt), before);
  EXPECT_EQ(faults::run(sweep(out), &output), 4) << output;
  EXPECT_EQ(contains(output, "propopt: output failed: "), "");
  EXPECT_EQ(faults::listing(mnt), before);
}

// A read-only file system (a tmpfs remounted read-only): its folder cannot be written in, a
// folder inside it cannot be made.
TEST(OutputFaults, AReadOnlyFileSystemIsAnOutputError) {
  const legacy::TempDir tmp("fault-readonly");
  const SmallTmpfs small(tmp / "mnt");
  if (!small.mounted) GTEST_SKIP() << "cannot mount a tmpfs here";
  const fs::path& mnt = small.path;
  fs::create_directories(mnt / "old");
  std::ofstream(mnt / "old" / "result.json") << "an earlier result";
  ASSERT_EQ(::mount(nullptr, mnt.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr), 0);
  const Listing before = faults::listing(mnt);
  std::string output;
  EXPECT_EQ(faults::run({"analyze", "--out", (mnt / "old").string()}, &output), 4) << output;
  EXPECT_EQ(contains(output, "propopt: output failed: --out " + (mnt / "old").string() +
                                 ": cannot write in the folder: Read-only file system"),
            "");
  EXPECT_EQ(faults::run({"analyze", "--out", (mnt / "new").string()}, &output), 4) << output;
  EXPECT_EQ(contains(output, "cannot create the folder " + (mnt / "new").string() + ": Read-only file system"), "");
  EXPECT_EQ(faults::listing(mnt), before);
}

// A second run on a busy --out is refused at once (the first holds the folder's lock); the first
// ends normally with its complete result, and nothing of the second.
TEST(OutputFaults, ASecondRunOnABusyFolderIsRefusedAtOnce) {
  const legacy::TempDir tmp("fault-busy");
  const fs::path out = tmp / "out";
  faults::Propopt first(sweep(out));
  ASSERT_TRUE(faults::wait_until(first, [&] { return faults::has_entry_containing(tmp.path(), ".propopt-staging."); }))
      << first.output();
  std::string output;
  EXPECT_EQ(faults::run({"analyze", "--out", out.string()}, &output), 4) << output;
  EXPECT_EQ(contains(output, "propopt: output failed: --out " + out.string() + ": in use by another propopt run"), "");
  EXPECT_EQ(first.wait(), 0) << first.output();
  EXPECT_EQ(names(faults::listing(out)), complete_set(sweep(out)));
}

namespace {

enum class Phase { running, drawing };

struct Stop {
  std::string command;  // "sweep" or "reproduce"
  int signal;
  Phase phase;
  bool earlier;  // --out already holds an earlier run and a user's file
  bool group = false;  // to the process group (Ctrl-C at a terminal: gnuplot gets it too)
};

std::string stop_name(const testing::TestParamInfo<Stop>& info) {
  const Stop& s = info.param;
  return s.command + "_" + (s.signal == SIGTERM ? "SIGTERM" : s.signal == SIGINT ? "SIGINT" : "SIGHUP") + "_" +
         (s.phase == Phase::running ? "Running" : "Drawing") + (s.earlier ? "_IntoAnEarlierRun" : "_IntoANewFolder") +
         (s.group ? "_ToTheProcessGroup" : "");
}

// gnuplot processes still running a script of `out` (an orphan the stopped run failed to kill).
int gnuplots_for(const fs::path& out) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    std::ifstream in(e.path() / "cmdline", std::ios::binary);
    const std::string cmd{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (cmd.rfind("gnuplot", 0) == 0 && cmd.find(out.string()) != std::string::npos) ++n;
  }
  return n;
}

class StoppedRun : public testing::TestWithParam<Stop> {};

}  // namespace

// A signal while the run computes (its staging folder made) or while gnuplot draws (a driver
// script in the staging): exit 128+N, "interrupted by signal N", --out exactly as before, no
// gnuplot left. While drawing, the run may finish first: then exit 0 and the complete result.
// Sent to the process group (Ctrl-C), gnuplot dies of it too: still a stop, not exit 0 or 4.
TEST_P(StoppedRun, LeavesTheFolderAsItWasOrComplete) {
  const Stop& s = GetParam();
  const legacy::TempDir tmp("fault-signal");
  const fs::path out = tmp / "out";
  if (s.earlier) earlier_run(out);
  const Listing before = faults::listing(out);
  const auto args = s.command == "sweep" ? sweep(out) : reproduce(out);
  faults::Propopt child(args);
  const std::string marker = s.phase == Phase::running ? ".propopt-staging." : "plots.gp";
  const bool reached = faults::wait_until(child, [&] { return faults::has_entry_containing(tmp.path(), marker); });
  if (s.group) child.signal_group(s.signal);
  else child.signal(s.signal);
  const int code = child.wait();
  const Listing after = faults::listing(out);
  EXPECT_TRUE(faults::hidden(after).empty()) << faults::hidden(after).front();
  EXPECT_EQ(gnuplots_for(out), 0);
  if (s.phase == Phase::running) {
    ASSERT_TRUE(reached) << child.output();
    EXPECT_EQ(code, 128 + s.signal) << child.output();  // a second or more of work was left
  }
  if (code == 0) {
    std::set<std::string> expected = complete_set(args);
    for (const auto& [name, contents] : before) expected.insert(name);
    EXPECT_EQ(names(after), expected);
    return;
  }
  EXPECT_EQ(code, 128 + s.signal) << child.output();
  EXPECT_EQ(contains(child.output(), "propopt: interrupted by signal " + std::to_string(s.signal)), "");
  EXPECT_EQ(after, before);
}

INSTANTIATE_TEST_SUITE_P(
    OutputFaults, StoppedRun,
    testing::Values(Stop{"sweep", SIGTERM, Phase::running, false}, Stop{"sweep", SIGINT, Phase::drawing, false},
                    Stop{"sweep", SIGHUP, Phase::running, true}, Stop{"sweep", SIGTERM, Phase::drawing, true},
                    Stop{"reproduce", SIGINT, Phase::running, true}, Stop{"reproduce", SIGTERM, Phase::drawing, false},
                    Stop{"reproduce", SIGINT, Phase::drawing, true},
                    Stop{"sweep", SIGINT, Phase::drawing, true, true}, Stop{"reproduce", SIGINT, Phase::drawing, false, true}),
    stop_name);
