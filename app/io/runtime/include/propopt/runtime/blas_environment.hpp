// OpenBLAS without its thread pool, set before the library starts (main() calls this first).
//
// Why: fem runs OpenBLAS one thread per call (fem/src/banded_cholesky.cpp), but the library,
// loaded with the executable, starts a pool of server threads in its constructor, each of which
// maps a 128 MiB work buffer at once and retries a failed mmap forever (OpenBLAS 0.3.21,
// driver/others/memory.c). Under an address-space limit (`ulimit -v` below about 170 MB) such a
// thread spins at 100 % CPU for the whole run and exit() then waits for it: even `propopt conmin`,
// which never calls BLAS, never ends. OPENBLAS_NUM_THREADS=1 in the environment before the library
// loads starts no pool; only exec can give the library that, so propopt sets it and runs itself
// again, once. The pool's threads would never have been used, so no result changes.
#pragma once

namespace propopt {

// Unless OPENBLAS_NUM_THREADS is "1" already: sets it and execs /proc/self/exe with `argv` (no
// return). If the exec fails, returns and the run goes on as before. Call before any thread starts.
void exec_with_single_threaded_blas(char** argv);

}  // namespace propopt
