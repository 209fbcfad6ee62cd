// The installed stop check (stop_check.hpp).
#include "propopt/coupling/stop_check.hpp"

#include <atomic>

namespace propopt {
namespace {
std::atomic<void (*)()> installed{nullptr};
}  // namespace

void set_stop_check(void (*check)()) noexcept { installed.store(check); }

void check_stop() {
  if (auto* check = installed.load(std::memory_order_relaxed)) check();
}

fem::SolveMonitor stop_check_monitor() {
  if (installed.load() == nullptr) return {};
  return [](fem::SolvePhase, long, long) { check_stop(); };
}

}  // namespace propopt
