// The application's stop check in the long loops of the coupled analysis (the load basis, the
// assembly of the blade's plate model): coupling sits below the runtime library, whose interrupt.hpp
// owns the signal flag, so main() installs the check (propopt/runtime/interrupt.hpp's
// throw_if_interrupted, which throws Interrupted when a signal has arrived) after the handlers.
// Without it (unit tests) nothing is checked.
#pragma once

#include "fem/plate_model.hpp"

namespace propopt {

// Installs `check` (set once, before any thread starts; nullptr: none).
void set_stop_check(void (*check)()) noexcept;

// Calls the installed check: returns, or throws what it throws.
void check_stop();

// A fem::SolveMonitor that calls check_stop() (empty when no check is installed, so fem makes no
// calls): fem's assembly checks once an element, its solve before and after the back-substitution.
fem::SolveMonitor stop_check_monitor();

}  // namespace propopt
