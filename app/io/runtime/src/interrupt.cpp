// Signal flag and blocking (interrupt.hpp).
#include "propopt/runtime/interrupt.hpp"

#include <pthread.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

#include "propopt/base/errors.hpp"
#include "propopt/runtime/quit_cleanup.hpp"

namespace propopt {
namespace {

volatile std::sig_atomic_t received = 0;
volatile std::sig_atomic_t line_open = 0;  // a progress line without its newline is on stderr
// SignalBlocks alive (the final renames), in any thread: atomic, since several threads may open
// one at once, and lock-free, since the handler reads it.
std::atomic<int> blocked_sections{0};
// The signals that were ignored when propopt started (nohup, a background job of a script, a
// caller that ignores SIGPIPE): the stopping ones stay ignored in propopt, and all of them in the
// programs it runs.
sigset_t ignored_at_start;
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads blocked_sections");

// write(2) of a C string (async-signal-safe), after a newline if a progress line is open.
void say(const char* text) noexcept {
  if (line_open) (void)!::write(STDERR_FILENO, "\n", 1);
  line_open = 0;
  (void)!::write(STDERR_FILENO, text, std::strlen(text));
}

// "130" for 130, into buf (at least 4 characters); async-signal-safe.
const char* decimal(int value, char* buf) noexcept {
  char* p = buf + 3;
  *p = '\0';
  do *--p = static_cast<char>('0' + value % 10), value /= 10;
  while (value > 0 && p > buf);
  return p;
}

// The first signal only sets the flag (the run stops at its next check and cleans up as it
// unwinds); a second one while it is pending ends the process at once: a long step that makes no
// check (a LAPACK factorization) cannot be waited for. Everything here is async-signal-safe.
extern "C" void on_signal(int signal_number) {
  if (received == 0) {
    received = signal_number;
    say("propopt: stopping at the next check; press Ctrl-C again to quit now\n");
    return;
  }
  // The final renames block the signals in their thread only; a second signal another thread
  // takes meanwhile must not cut them half-way (they take milliseconds): the first one stands.
  if (blocked_sections > 0) return;
  char code[4];
  say("propopt: quit now on a second signal; removing the staged outputs, exit ");
  say(decimal(kExitSignalBase + signal_number, code));
  say("\n");
  run_quit_cleanup();
  ::_exit(kExitSignalBase + signal_number);
}

sigset_t stopping_signals() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
  return set;
}

}  // namespace

void install_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocked wait returns EINTR and looks at the flag
  sigemptyset(&ignored_at_start);
  for (int s : kChildResetSignals) {  // before SIGXFSZ is ignored below: the caller's disposition
    struct sigaction inherited {};
    sigaction(s, nullptr, &inherited);
    if (inherited.sa_handler == SIG_IGN) sigaddset(&ignored_at_start, s);
  }
  for (int s : {SIGINT, SIGTERM, SIGHUP})
    if (!ignored_since_start(s)) sigaction(s, &action, nullptr);  // `nohup propopt ...`: the caller's choice stands
  std::signal(SIGXFSZ, SIG_IGN);
}

bool ignored_since_start(int signal_number) noexcept { return sigismember(&ignored_at_start, signal_number) == 1; }

int interrupt_signal() noexcept { return received; }

void set_progress_line_open(bool open) noexcept { line_open = open ? 1 : 0; }

void throw_if_interrupted() {
  if (const int s = received) throw Interrupted(s);
}

SignalBlock::SignalBlock() {
  const sigset_t set = stopping_signals();
  blocked_sections.fetch_add(1);
  pthread_sigmask(SIG_BLOCK, &set, &previous_);
}

SignalBlock::~SignalBlock() {
  pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  blocked_sections.fetch_sub(1);
}

}  // namespace propopt
