// Test support of the fault-injection suite: the real `propopt` run as a child process (with a
// file-size limit, stopped by a signal at a chosen moment) and a folder's whole state, to check
// that a failed or stopped run leaves --out exactly as it was.
#pragma once

#include <sys/resource.h>
#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace faults {

// A running `propopt ARGS...` (working folder: the source tree), its stdout and stderr in a log.
class Propopt {
 public:
  // `file_size_limit`: RLIMIT_FSIZE in bytes for the child (RLIM_INFINITY: none). `as_nobody`: the
  // child drops root's rights (uid and gid 65534) before it runs propopt, so permissions count.
  // `memory_limit`: RLIMIT_AS in bytes (ulimit -v), with one OpenBLAS thread, so that the address
  // space propopt starts with does not depend on the machine's cores.
  explicit Propopt(const std::vector<std::string>& args, rlim_t file_size_limit = RLIM_INFINITY, bool as_nobody = false,
                   rlim_t memory_limit = RLIM_INFINITY);
  ~Propopt();  // a child still running is killed
  Propopt(const Propopt&) = delete;
  Propopt& operator=(const Propopt&) = delete;

  bool running();  // false once it has exited (then wait() returns at once)
  void signal(int signal_number);
  // To its whole process group (its own: propopt and the gnuplot it runs), as Ctrl-C at a terminal.
  void signal_group(int signal_number);
  int wait();  // the exit code; 1000 + N if the child was killed by signal N (never expected)
  std::string output() const;  // stdout and stderr so far

 private:
  pid_t pid_ = -1;
  int status_ = -1;
  bool reaped_ = false;
  std::filesystem::path log_;
};

// Runs to the end: the exit code, the output in *output.
int run(const std::vector<std::string>& args, std::string* output = nullptr, rlim_t file_size_limit = RLIM_INFINITY,
        bool as_nobody = false, rlim_t memory_limit = RLIM_INFINITY);

// Waits (polling) until `condition` holds or the child has exited; true if it holds.
bool wait_until(Propopt& child, const std::function<bool()>& condition);

// Every entry under `dir` (recursive, hidden ones included): relative path -> contents ("/" for
// a folder). Empty when dir does not exist.
using Listing = std::map<std::string, std::string>;
Listing listing(const std::filesystem::path& dir);

// Names in `l` that start with '.' at any level (staging folders, temporaries).
std::vector<std::string> hidden(const Listing& l);

// True if some entry under dir (recursive) has a name containing `part`.
bool has_entry_containing(const std::filesystem::path& dir, const std::string& part);

}  // namespace faults
