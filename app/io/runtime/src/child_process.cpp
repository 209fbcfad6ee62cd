// fork/exec and a wait that watches the signal flag (child_process.hpp).
#include "propopt/runtime/child_process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <string_view>

#include "propopt/base/errors.hpp"
#include "propopt/runtime/interrupt.hpp"
#include "propopt/runtime/quit_cleanup.hpp"

extern char** environ;

namespace propopt {

std::string ChildStatus::text() const {
  if (!started) return "could not be started";
  if (exited) return "exit status " + std::to_string(code);
  return "killed by signal " + std::to_string(signal);
}

namespace {

ChildStatus status_of(int raw) {
  ChildStatus s;
  s.started = true;
  s.exited = WIFEXITED(raw);
  if (s.exited) s.code = WEXITSTATUS(raw);
  else if (WIFSIGNALED(raw)) s.signal = WTERMSIG(raw);
  return s;
}

// Waits for `pid`, looking at the signal flag every few milliseconds (a signal may be delivered to
// any thread, so an EINTR in this one cannot be relied on).
int wait_watching_signals(pid_t pid) {
  int raw = 0;
  long pause_ns = 1'000'000;
  for (;;) {
    const pid_t r = ::waitpid(pid, &raw, WNOHANG);
    if (r == pid) return raw;
    if (r < 0 && errno != EINTR) return -1;
    if (const int s = interrupt_signal()) {
      ::kill(pid, SIGTERM);
      while (::waitpid(pid, &raw, 0) < 0 && errno == EINTR) {
      }
      throw Interrupted(s);
    }
    const timespec t{0, pause_ns};
    ::nanosleep(&t, nullptr);
    pause_ns = std::min(pause_ns * 2, 10'000'000L);
  }
}

// `name` itself if it has a '/', else the first executable `dir/name` of PATH; empty if none.
// Found before fork(), since the child may only make async-signal-safe calls.
std::string on_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  std::string_view dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  while (true) {
    const std::size_t colon = dirs.find(':');
    const std::string dir(dirs.substr(0, colon));
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    if (colon == std::string_view::npos) return {};
    dirs.remove_prefix(colon + 1);
  }
}

// Reports errno on `report` (the parent reads it: the program could not be run) and exits 127.
[[noreturn]] void child_failed(int report) {
  const int error = errno;
  (void)!::write(report, &error, sizeof error);
  ::_exit(127);
}

// `fd` as descriptor `target` of the program: opened close-on-exec, so that only the copy dup2
// makes survives the exec (when open returned `target` itself, its close-on-exec flag is cleared).
bool move_to(int fd, int target) {
  if (fd < 0) return false;
  if (fd == target) return ::fcntl(fd, F_SETFD, 0) == 0;
  return ::dup2(fd, target) >= 0;
}

// In the child, between fork and exec (async-signal-safe calls only), with every signal blocked
// (start_child): the standard streams, the working folder, the signals at their defaults (those
// ignored when propopt started stay ignored, interrupt.hpp) and unblocked, and SIGTERM when
// propopt dies (even by SIGKILL, which no handler sees: the child must not outlive it).
[[noreturn]] void exec_child(const char* program, char* const* args, const char* stderr_path,
                             const char* folder, pid_t parent, int report) {
  if (::prctl(PR_SET_PDEATHSIG, SIGTERM) != 0) child_failed(report);
  if (::getppid() != parent) ::_exit(127);  // propopt died before the prctl took effect
  if (!move_to(::open("/dev/null", O_RDONLY | O_CLOEXEC), 0) || !move_to(::open("/dev/null", O_WRONLY | O_CLOEXEC), 1) ||
      !move_to(::open(stderr_path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666), 2))
    child_failed(report);
  if (*folder != '\0' && ::chdir(folder) != 0) child_failed(report);
  for (int s : kChildResetSignals) {  // propopt's handler must not run in the child
    struct sigaction action {};
    action.sa_handler = ignored_since_start(s) ? SIG_IGN : SIG_DFL;
    sigemptyset(&action.sa_mask);
    ::sigaction(s, &action, nullptr);
  }
  sigset_t none;
  sigemptyset(&none);
  ::pthread_sigmask(SIG_SETMASK, &none, nullptr);
  ::execve(program, args, environ);
  child_failed(report);
}

// Starts argv[0] and returns its pid, or -1 if it could not be run (not found, or exec failed:
// the child's errno comes back through a close-on-exec pipe, which closes unread on success).
pid_t start_child(const std::vector<std::string>& argv, const std::filesystem::path& stderr_file,
                  const std::filesystem::path& folder) {
  const std::string program = on_path(argv.at(0));
  if (program.empty()) return -1;
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string err = stderr_file.empty() ? std::string("/dev/null") : stderr_file.string();
  const std::string dir = folder.string();
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) return -1;
  const pid_t parent = ::getpid();
  // Every signal blocked across fork, until the child has reset the dispositions: a signal in
  // between would run propopt's handler in the child (its own flag, a forced quit's cleanup).
  sigset_t all, previous;
  sigfillset(&all);
  ::pthread_sigmask(SIG_BLOCK, &all, &previous);
  const pid_t pid = ::fork();
  if (pid == 0) exec_child(program.c_str(), args.data(), err.c_str(), dir.c_str(), parent, report[1]);
  ::pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  ::close(report[1]);
  int child_errno = 0;
  ssize_t n = 0;
  while ((n = ::read(report[0], &child_errno, sizeof child_errno)) < 0 && errno == EINTR) {
  }
  ::close(report[0]);
  if (pid < 0) return -1;
  if (n > 0) {  // exec failed: reap the child
    while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
    }
    return -1;
  }
  return pid;
}

}  // namespace

ChildStatus run_child(const std::vector<std::string>& argv, const std::filesystem::path& stderr_file,
                      const std::filesystem::path& working_folder) {
  throw_if_interrupted();
  const pid_t pid = start_child(argv, stderr_file, working_folder);
  if (pid < 0) return {};
  const QuitKillsChild kill_on_quit(pid);  // a forced quit (second Ctrl-C) leaves no gnuplot behind
  const int raw = wait_watching_signals(pid);
  if (raw < 0) return {};
  return status_of(raw);
}

}  // namespace propopt
