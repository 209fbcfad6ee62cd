#include "fault_run.hpp"

#include <fcntl.h>
#include <grp.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>

namespace faults {

namespace fs = std::filesystem;

Propopt::Propopt(const std::vector<std::string>& args, rlim_t file_size_limit, bool as_nobody, rlim_t memory_limit) {
  static std::atomic<int> counter{0};
  log_ = fs::temp_directory_path() / ("propopt-fault-log-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::vector<std::string> argv{PROPOPT_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    ::setpgid(0, 0);  // a process group of its own, as a terminal's foreground job
    if (::chdir(PROPOPT_SOURCE_DIR) != 0) ::_exit(126);
    const int fd = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) ::_exit(126);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::close(fd);
    if (as_nobody && (::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(126);
    if (file_size_limit != RLIM_INFINITY) {
      const rlimit limit{file_size_limit, file_size_limit};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    if (memory_limit != RLIM_INFINITY) {
      ::setenv("OPENBLAS_NUM_THREADS", "1", 1);
      const rlimit limit{memory_limit, memory_limit};
      ::setrlimit(RLIMIT_AS, &limit);
    }
    std::vector<char*> c;
    for (auto& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    ::execv(c[0], c.data());
    ::_exit(127);
  }
}

Propopt::~Propopt() {
  if (!reaped_ && pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status_, 0);
  }
  std::error_code ec;
  fs::remove(log_, ec);
}

bool Propopt::running() {
  if (reaped_) return false;
  const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
  if (r == pid_) reaped_ = true;
  return !reaped_;
}

void Propopt::signal(int signal_number) {
  if (running()) ::kill(pid_, signal_number);
}

void Propopt::signal_group(int signal_number) {
  if (running()) ::kill(-pid_, signal_number);
}

int Propopt::wait() {
  if (!reaped_) {
    while (::waitpid(pid_, &status_, 0) < 0) {
    }
    reaped_ = true;
  }
  if (WIFEXITED(status_)) return WEXITSTATUS(status_);
  return 1000 + WTERMSIG(status_);
}

std::string Propopt::output() const {
  std::ifstream in(log_, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int run(const std::vector<std::string>& args, std::string* output, rlim_t file_size_limit, bool as_nobody,
        rlim_t memory_limit) {
  Propopt p(args, file_size_limit, as_nobody, memory_limit);
  const int code = p.wait();
  if (output) *output = p.output();
  return code;
}

bool wait_until(Propopt& child, const std::function<bool()>& condition) {
  // No deadline of its own: the child ends by itself, and CTest's timeout bounds a hung one.
  while (true) {
    if (condition()) return true;
    if (!child.running()) return condition();
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
}

Listing listing(const fs::path& dir) {
  Listing l;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return l;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string rel = it->path().lexically_relative(dir).string();
    if (it->is_directory()) {
      l[rel] = "/";
      continue;
    }
    std::ifstream in(it->path(), std::ios::binary);
    l[rel] = {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  return l;
}

std::vector<std::string> hidden(const Listing& l) {
  std::vector<std::string> names;
  for (const auto& [name, contents] : l)
    for (const auto& part : fs::path(name))
      if (part.string().front() == '.') {
        names.push_back(name);
        break;
      }
  return names;
}

bool has_entry_containing(const fs::path& dir, const std::string& part) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().filename().string().find(part) != std::string::npos) return true;
  return false;
}

}  // namespace faults
