# app: the coupled aeroelastic analysis (the paper's Fig. 2), its files and processes, the studies built
# on it and the command-line tool `propopt`, as libraries with one direction of use:
#   cli -> studies -> case_formats -> coupling -> fem, bem
#   cli -> conmin_lab (tools/conmin_lab) -> conmin; both use the io libraries below
#   formats (generic files), runtime (signals, child processes, atomic output), plot -> base
#   base: error kinds and exit codes, allowed input ranges, size limits (used by all of app).
# mpi: the optional MPI job of `propopt study search` (used by cli only).
# Each library's include/ folder holds only its public headers, under its own prefix
# (`propopt/<library>/...`), and is the only include directory it gives: a header of a library that
# a target does not link cannot be included.
add_subdirectory(base)
add_subdirectory(coupling)
add_subdirectory(io)
add_subdirectory(studies)
add_subdirectory(mpi)
add_subdirectory(cli)
