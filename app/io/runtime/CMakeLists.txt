# propopt_runtime: the process around a run: signal handlers and the interrupt flag, clean-up at exit,
# child processes, the output folder committed all or nothing (atomic_output, output_journal),
# progress lines, the OpenBLAS environment.
add_library(propopt_runtime
  src/atomic_output.cpp
  src/blas_environment.cpp
  src/child_process.cpp
  src/interrupt.cpp
  src/output_journal.cpp
  src/progress.cpp
  src/quit_cleanup.cpp)
target_include_directories(propopt_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(propopt_runtime PRIVATE ${PROPOPT_WARNINGS})
target_link_libraries(propopt_runtime PUBLIC propopt_base propopt::common PRIVATE Threads::Threads)
