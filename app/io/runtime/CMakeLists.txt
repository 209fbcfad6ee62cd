# propopt_runtime: the process around a run: signal handlers and the interrupt flag, clean-up at exit,
# child processes, the output folder committed all or nothing (atomic_output, output_journal),
# progress lines, the OpenBLAS environment.
propopt_library(propopt_runtime
  SOURCES
    src/atomic_output.cpp
    src/blas_environment.cpp
    src/child_process.cpp
    src/interrupt.cpp
    src/output_journal.cpp
    src/progress.cpp
    src/quit_cleanup.cpp
  PUBLIC propopt_base propopt::common
  PRIVATE Threads::Threads)
