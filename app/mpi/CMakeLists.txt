# propopt_mpi: the ranks of an MPI job for `propopt study search` (mpirun / srun). Optional: without
# an MPI found by CMake's FindMPI the library is the one-rank stand-in and the search runs on threads.
# The C API from C++ (the project enables no C compiler); the deprecated C++ bindings are not used.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX QUIET)
propopt_library(propopt_mpi SOURCES src/search_mpi.cpp PUBLIC propopt_studies)
if(MPI_CXX_FOUND)
  target_link_libraries(propopt_mpi PRIVATE MPI::MPI_CXX)
  target_compile_definitions(propopt_mpi PRIVATE PROPOPT_HAVE_MPI=1)
  message(STATUS "propopt: study search with MPI (${MPI_CXX_LIBRARIES})")
else()
  message(STATUS "propopt: MPI not found; study search runs on threads only")
endif()
set(PROPOPT_MPI_FOUND ${MPI_CXX_FOUND} CACHE INTERNAL "MPI found for study search")
set(PROPOPT_MPIEXEC ${MPIEXEC_EXECUTABLE} CACHE INTERNAL "mpirun of the MPI found")
