// Signal flag and blocking (interrupt.hpp).
#include "interrupt.hpp"

#include <pthread.h>

#include "errors.hpp"

namespace propopt {
namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void on_signal(int signal_number) { received = signal_number; }  // async-signal-safe: one store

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
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &action, nullptr);
  std::signal(SIGXFSZ, SIG_IGN);
}

int interrupt_signal() noexcept { return received; }

void throw_if_interrupted() {
  if (const int s = received) throw Interrupted(s);
}

SignalBlock::SignalBlock() {
  const sigset_t set = stopping_signals();
  pthread_sigmask(SIG_BLOCK, &set, &previous_);
}

SignalBlock::~SignalBlock() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

}  // namespace propopt
