# Fault injection (issue 16): the real `propopt` under output faults and signals — a file-size
# limit, a full file system (tmpfs, skipped where it cannot be mounted), a folder that is a file or
# cannot be made, two runs on one --out, SIGTERM/SIGINT/SIGHUP at several moments — each checking
# the exit status, the message, and that --out holds the complete result or nothing new.
propopt_add_test(fault_tests LABELS faults
  SOURCES fault_test.cpp fault_run.cpp
  LIBS legacy_cli_run)
add_dependencies(fault_tests propopt)
