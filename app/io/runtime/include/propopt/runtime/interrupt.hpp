// The signal discipline of a run: SIGINT, SIGTERM and SIGHUP only set a flag (an async-signal-safe
// handler, which says on stderr that the run stops at its next check), and the long loops (parallel tasks, CONMIN's requests, the wait for gnuplot) call
// throw_if_interrupted(), which throws Interrupted{signal} (exit 128+N). The unwinding removes the
// run's staging folder (atomic_output.hpp), so a stopped run leaves --out as it was. SIGXFSZ is
// ignored, so that a write over the file-size limit fails with EFBIG (an OutputError) instead of
// killing the process with its temporaries in place.
// A second signal while the first is pending (a long step without checks, e.g. a LAPACK
// factorization, or the unwinding itself) quits at once: the handler kills the registered
// children, removes what the run has staged (quit_cleanup.hpp) and calls _exit(128+N).
//
//   install_signal_handlers();   // once, in main()
//   for (...) { throw_if_interrupted(); ... }
//   { SignalBlock block; ...the final renames... }   // a signal waits until they are done
#pragma once

#include <csignal>

namespace propopt {

// Installs the flag-setting handlers (without SA_RESTART, so a blocking call returns EINTR) and
// ignores SIGXFSZ. A stopping signal ignored when propopt started (SIG_IGN inherited, as `nohup`
// sets SIGHUP) stays ignored. Without it (unit tests) the flag is never set.
void install_signal_handlers();

// The signals whose disposition propopt may have changed, which a child program gets back at
// their defaults (child_process.hpp): the stopping ones (handled), SIGXFSZ (ignored) and SIGPIPE.
inline constexpr int kChildResetSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGXFSZ, SIGPIPE};

// True for one of kChildResetSignals when it was ignored at install_signal_handlers(): a child
// program (child_process.hpp) keeps it ignored too.
bool ignored_since_start(int signal_number) noexcept;

// The signal that stopped the run, or 0.
int interrupt_signal() noexcept;

// The progress display (progress.hpp) tells the handler that its line on stderr has no newline yet,
// so that the handler's message starts on a line of its own.
void set_progress_line_open(bool open) noexcept;

// Throws Interrupted{signal} when a signal arrived.
void throw_if_interrupted();

// Blocks SIGINT, SIGTERM and SIGHUP in the calling thread for its lifetime; a signal sent
// meanwhile is delivered (sets the flag) when it ends.
class SignalBlock {
 public:
  SignalBlock();
  ~SignalBlock();
  SignalBlock(const SignalBlock&) = delete;
  SignalBlock& operator=(const SignalBlock&) = delete;

 private:
  sigset_t previous_;
};

}  // namespace propopt
