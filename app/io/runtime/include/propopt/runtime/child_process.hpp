// Runs another program (gnuplot) in propopt's signal discipline (interrupt.hpp): fork and exec, not
// system() (which ignores SIGINT in the caller while the child runs), with the child's signals at
// their defaults (those ignored when propopt started stay ignored: nohup); while propopt waits, a
// SIGINT/SIGTERM/SIGHUP to propopt stops the child (SIGTERM, then reaped) and throws Interrupted,
// so no child outlives an interrupted run. The child also gets SIGTERM when propopt dies by a
// signal no handler sees (SIGKILL: prctl PR_SET_PDEATHSIG, which posix_spawn cannot set).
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
// `stderr_file` (empty: /dev/null), in `working_folder` (empty: propopt's), and waits for it.
// Throws Interrupted after a signal.
ChildStatus run_child(const std::vector<std::string>& argv, const std::filesystem::path& stderr_file,
                      const std::filesystem::path& working_folder = {});

}  // namespace propopt
