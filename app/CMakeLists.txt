# app: the coupled aeroelastic analysis (the paper's Fig. 2), its file formats, the studies built
# on it and the command-line tool `propopt`, as four libraries with one direction of use:
#   cli -> studies -> coupling -> fem, bem        io (file formats) is used by cli and studies.
# mpi: the optional MPI job of `propopt study search` (used by cli only).
# Each folder's include directory is its library's public interface, so a header of a library that
# a target does not link cannot be included by mistake.
add_subdirectory(coupling)
add_subdirectory(io)
add_subdirectory(studies)
add_subdirectory(mpi)
add_subdirectory(cli)
