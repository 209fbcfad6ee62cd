# Fault injection: the real `propopt` under output faults and signals — a file-size
# limit, a full file system (tmpfs, skipped where it cannot be mounted), a folder that is a file or
# cannot be made, two runs on one --out, SIGTERM/SIGINT/SIGHUP at several moments — each checking
# the exit status, the message, and that --out holds the complete result or nothing new; a second
# signal that quits at once (forced_quit_test.cpp); SIGKILL at every step of the commit and of its
# roll-back (commit_kill_test.cpp); memory exhausted while the outputs are built (output_memory_test.cpp).
propopt_add_test(fault_tests LABELS faults
  SOURCES fault_test.cpp forced_quit_test.cpp commit_kill_test.cpp output_memory_test.cpp fault_run.cpp
  LIBS cli_runner propopt_runtime propopt_plot)
add_dependencies(fault_tests propopt)
# An address-space limit (exit 5, never OpenBLAS's endless retry), an inherited ignored
# SIGHUP, a stop in the long loops of a large blade, and gnuplot after a SIGKILL of propopt.
propopt_add_test(resource_tests LABELS faults
  SOURCES resource_test.cpp
  LIBS cli_runner)
add_dependencies(resource_tests propopt)
