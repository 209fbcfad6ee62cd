// posix_spawn and a wait that watches the signal flag (child_process.hpp).
#include "child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <ctime>

#include "errors.hpp"
#include "interrupt.hpp"
#include "quit_cleanup.hpp"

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

}  // namespace

ChildStatus run_child(const std::vector<std::string>& argv, const std::filesystem::path& stderr_file) {
  throw_if_interrupted();
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, 2, stderr_file.empty() ? "/dev/null" : stderr_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0666);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults, none;
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGXFSZ, SIGPIPE}) sigaddset(&defaults, s);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int error = ::posix_spawnp(&pid, args[0], &files, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) return {};
  const QuitKillsChild kill_on_quit(pid);  // a forced quit (second Ctrl-C) leaves no gnuplot behind
  const int raw = wait_watching_signals(pid);
  if (raw < 0) return {};
  return status_of(raw);
}

}  // namespace propopt
