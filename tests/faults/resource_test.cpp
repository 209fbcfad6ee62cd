// propopt under an address-space limit, inherited ignored signals, a stop during the long
// loops of a large blade, and SIGKILL while gnuplot runs. Each run of the real executable has a
// deadline, so that a regression (a hang) fails the test instead of stalling the suite.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"  // legacy::TempDir, default_case_with_absolute_paths

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// What the child gets before it runs propopt.
struct ChildSetup {
  rlim_t address_space = RLIM_INFINITY;  // RLIMIT_AS in bytes (`ulimit -v`)
  bool ignore_hangup = false;            // SIGHUP ignored, as `nohup` leaves it
  std::string path_prefix;               // a folder put first on PATH (a fake gnuplot)
  bool ignore_pipe = false;              // SIGPIPE ignored, as some callers (Python's subprocess) leave it
};
ChildSetup address_space(rlim_t bytes) { return {bytes, false, {}}; }

// A `propopt ARGS...` child with its output in `log`; killed (SIGKILL) by the destructor if it
// is still running.
class Child {
 public:
  Child(const std::vector<std::string>& args, const ChildSetup& setup, const fs::path& log) : log_(log) {
    std::vector<std::string> argv{PROPOPT_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> c;
    for (auto& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    const std::string path = setup.path_prefix.empty() ? std::string(std::getenv("PATH"))
                                                       : setup.path_prefix + ":" + std::getenv("PATH");
    pid_ = ::fork();
    if (pid_ != 0) return;
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || ::chdir(PROPOPT_SOURCE_DIR) != 0) ::_exit(126);
    ::dup2(fd, 1), ::dup2(fd, 2);
    ::close_range(3, ~0U, 0);  // propopt starts with its standard streams only, whatever the test runner holds
    if (setup.ignore_hangup) ::signal(SIGHUP, SIG_IGN);
    if (setup.ignore_pipe) ::signal(SIGPIPE, SIG_IGN);
    const rlimit limit{setup.address_space, setup.address_space};
    if (setup.address_space != RLIM_INFINITY) ::setrlimit(RLIMIT_AS, &limit);
    ::setenv("PATH", path.c_str(), 1);
    ::execv(c[0], c.data());
    ::_exit(127);
  }
  ~Child() {
    if (!done_) ::kill(pid_, SIGKILL), ::waitpid(pid_, nullptr, 0);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  // The exit code, 1000 + N if killed by signal N, or -1 if still running after `seconds`.
  int wait(double seconds) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (Clock::now() < deadline) {
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        done_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
  }
  std::string output() const {
    std::ifstream in(log_, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

 private:
  pid_t pid_ = -1;
  bool done_ = false;
  fs::path log_;
};

// The default case with its blade cut into `elements` span elements, written into `dir`.
fs::path blade_case(const fs::path& dir, int elements) {
  nlohmann::json c = legacy::default_case_with_absolute_paths();
  c["analysis"]["elements"] = elements;
  const fs::path file = dir / ("blade" + std::to_string(elements) + ".json");
  std::ofstream(file) << c.dump(2);
  return file;
}

bool holds(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

// OpenBLAS retried its failed buffer mmap forever inside dpbtrf (100 % CPU, a single SIGTERM
// ignored): under `ulimit -v 600000` a reproduce run spun until killed. Now the buffers
// are reserved before the first factorization, so the run either fits or says "out of memory"
// (exit 5), with nothing written to --out, well within the deadline.
TEST(MemoryExhaustion, TheIssuesReproduceRunUnderUlimitEndsInsteadOfSpinning) {
  if (legacy::built_with_address_sanitizer()) GTEST_SKIP() << "an address-space limit cannot hold an AddressSanitizer build";
  const legacy::TempDir tmp("resource-reproduce");
  Child run({"reproduce", "--variants", "proxy", "--tables", "2", "--grid", "5", "--no-sweep", "--no-constrained",
             "--quiet", "--out", (tmp / "out").string()},
            address_space(600000ull * 1024), tmp / "log");
  const int code = run.wait(120);
  ASSERT_NE(code, -1) << "still running after 120 s: " << run.output();
  if (code == 5) {
    EXPECT_TRUE(holds(run.output(), "propopt: out of memory")) << run.output();
    EXPECT_FALSE(fs::exists(tmp / "out"));
  } else {
    EXPECT_EQ(code, 0) << run.output();
  }
}

// A limit that holds the program (about 60 MB of address space) and the default blade but not
// one 128 MiB BLAS buffer (here 60 to 180 MB gave exit 5): "out of memory" at once, nothing written.
TEST(MemoryExhaustion, NoRoomForABlasBufferIsExitFive) {
  if (legacy::built_with_address_sanitizer()) GTEST_SKIP() << "an address-space limit cannot hold an AddressSanitizer build";
  const legacy::TempDir tmp("resource-analyze");
  Child run({"analyze", "--out", (tmp / "out").string()}, address_space(120ull << 20), tmp / "log");
  const int code = run.wait(60);
  ASSERT_NE(code, -1) << "still running after 60 s: " << run.output();
  EXPECT_EQ(code, 5) << run.output();
  EXPECT_TRUE(holds(run.output(), "propopt: out of memory")) << run.output();
  EXPECT_FALSE(fs::exists(tmp / "out"));
}

// `nohup propopt sweep ... &` died of the hangup (exit 129): an inherited SIG_IGN now stays, and
// the run completes as if nothing had happened.
TEST(Signals, AHangupIgnoredByTheCallerStaysIgnored) {
  const legacy::TempDir tmp("resource-nohup");
  Child run({"sweep", "--theta", "-90:90:2", "--J", "0.45,0.5", "--beta75", "15", "--quiet", "--out", (tmp / "out").string()},
            {RLIM_INFINITY, true, {}}, tmp / "log");
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  // The hangup must reach a running sweep (waitid with WNOWAIT looks without reaping it).
  siginfo_t info{};
  ASSERT_EQ(::waitid(P_PID, static_cast<id_t>(run.pid()), &info, WEXITED | WNOHANG | WNOWAIT), 0);
  ASSERT_EQ(info.si_pid, 0) << "the sweep ended before the hangup was sent: " << run.output();
  ::kill(run.pid(), SIGHUP);
  EXPECT_EQ(run.wait(120), 0) << run.output();
  EXPECT_TRUE(fs::exists(tmp / "out" / "sweep.csv"));
}

// The load basis of a 2000-element blade integrates every element over the whole mesh (minutes)
// and never looked at the signal flag: SIGTERM now stops it within seconds (exit 143), --out
// untouched.
TEST(Signals, TheLoadBasisOfALargeBladeStopsOnSigterm) {
  const legacy::TempDir tmp("resource-basis");
  Child run({"analyze", blade_case(tmp.path(), 2000).string(), "--out", (tmp / "out").string()}, {}, tmp / "log");
  std::this_thread::sleep_for(std::chrono::seconds(2));
  ::kill(run.pid(), SIGTERM);
  const auto sent = Clock::now();
  const int code = run.wait(30);
  ASSERT_NE(code, -1) << "still running 30 s after SIGTERM";
  EXPECT_EQ(code, 128 + SIGTERM) << run.output();
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - sent).count(), 10.0);
  EXPECT_FALSE(fs::exists(tmp / "out"));
}

// SIGKILL of propopt (no handler runs) left gnuplot running, reparented to init. The child now
// gets SIGTERM when propopt dies (PR_SET_PDEATHSIG). A fake gnuplot on PATH answers --version and
// then sleeps, writing its pid, so the test sees the process propopt started.
TEST(Signals, GnuplotDiesWithASigkilledPropopt) {
  const legacy::TempDir tmp("resource-orphan");
  const fs::path bin = tmp / "bin", pid_file = tmp / "gnuplot.pid";
  fs::create_directories(bin);
  std::ofstream(bin / "gnuplot") << "#!/bin/sh\n[ \"$1\" = --version ] && { echo 'gnuplot 5.4 patchlevel 4'; exit 0; }\n"
                                 << "echo $$ > '" << pid_file.string() << ".tmp' && mv '" << pid_file.string()
                                 << ".tmp' '" << pid_file.string() << "'\nexec sleep 60\n";
  fs::permissions(bin / "gnuplot", fs::perms::owner_all);
  Child run({"conmin", "reference/examples/tp37.json", "--plot", "--out", (tmp / "out").string()},
            {RLIM_INFINITY, false, bin.string()}, tmp / "log");
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while (!fs::exists(pid_file) && Clock::now() < deadline && run.wait(0.05) == -1) {
  }
  ASSERT_TRUE(fs::exists(pid_file)) << run.output();
  pid_t gnuplot = 0;
  std::ifstream(pid_file) >> gnuplot;
  ASSERT_GT(gnuplot, 0);
  ::kill(run.pid(), SIGKILL);
  EXPECT_EQ(run.wait(10), 1000 + SIGKILL);
  // Gone, or a zombie waiting for init to reap it: either way no longer running.
  auto running = [&] {
    std::ifstream stat("/proc/" + std::to_string(gnuplot) + "/stat");
    std::string pid, name, state;
    return stat >> pid >> name >> state && state != "Z";
  };
  const auto until = Clock::now() + std::chrono::seconds(5);
  while (running() && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(running()) << "the fake gnuplot " << gnuplot << " outlived propopt";
  if (running()) ::kill(gnuplot, SIGKILL);
}

// gnuplot got SIGPIPE at its default although propopt's caller ignored it, and kept the child's
// spare copies of /dev/null and of its stderr file open. A fake gnuplot on PATH records what it
// inherited: the ignored signals (SigIgn, bit N-1 for signal N) and its open descriptors.
TEST(Signals, GnuplotInheritsTheCallersIgnoredSigpipeAndOnlyItsStandardStreams) {
  const legacy::TempDir tmp("resource-inherit");
  const fs::path bin = tmp / "bin", report = tmp / "inherited";
  fs::create_directories(bin);
  std::ofstream(bin / "gnuplot") << "#!/bin/sh\n[ \"$1\" = --version ] && { echo 'gnuplot 5.4 patchlevel 4'; exit 0; }\n"
                                 << "grep SigIgn /proc/$$/status > '" << report.string() << "'\n"
                                 << "exec find /proc/self/fd/ -mindepth 1 -printf '%f %l\\n' >> '" << report.string() << "'\n";
  fs::permissions(bin / "gnuplot", fs::perms::owner_all);
  ChildSetup setup;
  setup.path_prefix = bin.string();
  setup.ignore_pipe = true;
  Child run({"conmin", "reference/examples/tp37.json", "--plot", "--out", (tmp / "out").string()}, setup, tmp / "log");
  ASSERT_NE(run.wait(60), -1) << run.output();
  std::ifstream in(report);
  ASSERT_TRUE(in) << "the fake gnuplot did not run: " << run.output();
  std::string label, mask;
  in >> label >> mask;
  ASSERT_EQ(label, "SigIgn:");
  const unsigned long long ignored = std::stoull(mask, nullptr, 16);
  EXPECT_NE(ignored & (1ull << (SIGPIPE - 1)), 0u) << "SIGPIPE, ignored by the caller, is at its default";
  EXPECT_EQ(ignored & (1ull << (SIGXFSZ - 1)), 0u) << "SIGXFSZ, ignored by propopt only, is still ignored";
  std::vector<std::pair<int, std::string>> fds;
  int fd = 0;
  std::string target;
  while (in >> fd >> target) fds.emplace_back(fd, target);
  std::string stderr_target;
  for (const auto& [n, t] : fds)
    if (n == 2) stderr_target = t;
  for (const auto& [n, t] : fds)
    if (n > 2) {
      EXPECT_TRUE(t != "/dev/null" && t != stderr_target) << "descriptor " << n << " (" << t << ") leaked";
    }
}
