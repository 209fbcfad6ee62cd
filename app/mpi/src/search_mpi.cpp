#include "propopt/mpi/search_mpi.hpp"

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

#ifdef PROPOPT_HAVE_MPI
#include <mpi.h>
#endif

namespace propopt {
namespace {

// The launchers' rank variables: OpenMPI's mpirun, PMIx (srun with OpenMPI), PMI-1/2 (srun, MPICH).
bool launched_as_mpi_job() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

}  // namespace

bool search_mpi_built() {
#ifdef PROPOPT_HAVE_MPI
  return true;
#else
  return false;
#endif
}

SearchMpiJob::SearchMpiJob() {
#ifdef PROPOPT_HAVE_MPI
  if (!launched_as_mpi_job()) return;
  int provided = 0;
  // Only the main thread calls MPI (the workers compute, the barrier is between their loops).
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {  // the workers are threads: MPI must tolerate them
    MPI_Finalize();
    throw std::runtime_error("study search: this MPI library provides thread level " + std::to_string(provided) +
                             ", below MPI_THREAD_FUNNELED (" + std::to_string(MPI_THREAD_FUNNELED) +
                             ") that the threaded search needs");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  active_ = true;
#else
  (void)launched_as_mpi_job;
#endif
}

SearchMpiJob::~SearchMpiJob() {
#ifdef PROPOPT_HAVE_MPI
  if (active_) MPI_Finalize();
#endif
}

SearchRanks SearchMpiJob::ranks() const {
  SearchRanks r;
  r.rank = rank_;
  r.size = size_;
#ifdef PROPOPT_HAVE_MPI
  // A polled barrier: MPI_Barrier spins, and a rank done early would take a core from those still computing.
  if (active_)
    r.barrier = [] {
      MPI_Request request;
      MPI_Ibarrier(MPI_COMM_WORLD, &request);
      int done = 0;
      for (MPI_Test(&request, &done, MPI_STATUS_IGNORE); !done; MPI_Test(&request, &done, MPI_STATUS_IGNORE))
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    };
#endif
  return r;
}

void SearchMpiJob::abort(int code) const {
#ifdef PROPOPT_HAVE_MPI
  if (active_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
#else
  (void)code;
#endif
}

}  // namespace propopt
