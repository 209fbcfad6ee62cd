// OpenBLAS's thread pool turned off before the library loads (blas_environment.hpp).
#include "propopt/runtime/blas_environment.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace propopt {

void exec_with_single_threaded_blas(char** argv) {
  const char* threads = std::getenv("OPENBLAS_NUM_THREADS");
  if (threads != nullptr && std::strcmp(threads, "1") == 0) return;
  if (::setenv("OPENBLAS_NUM_THREADS", "1", 1) != 0) return;
  ::execv("/proc/self/exe", argv);  // returns only on failure: then the pool stays, as before
}

}  // namespace propopt
