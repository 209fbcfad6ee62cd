// Runs another program (gnuplot) in propopt's signal discipline (interrupt.hpp): posix_spawn, not
// system() (which ignores SIGINT in the caller while the child runs), with the child's signals at
// their defaults; while propopt waits, a SIGINT/SIGTERM/SIGHUP to propopt stops the child
// (SIGTERM, then reaped) and throws Interrupted, so no child outlives an interrupted run.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace propopt {

struct ChildStatus {
  bool started = false;  // false: the program could not be run (not found)
  bool exited = false;   // ended by exit(): code is its status; else killed by `signal`
  int code = -1;
  int signal = 0;
  bool ok() const { return started && exited && code == 0; }
  std::string text() const;  // "exit status 1", "killed by signal 9", "could not be started"
};

// Runs argv[0] (found on PATH) with argv, stdin and stdout on /dev/null, stderr into
// `stderr_file` (empty: /dev/null), and waits for it. Throws Interrupted after a signal.
ChildStatus run_child(const std::vector<std::string>& argv, const std::filesystem::path& stderr_file);

}  // namespace propopt
