// The MPI job of `propopt study search`: when propopt was started by mpirun or srun (the launcher's
// environment names a rank), MPI is initialised and the search spreads its combinations over the
// ranks; otherwise, or in a build without MPI, this process is the only rank.
#pragma once

#include "propopt/studies/search/search.hpp"

namespace propopt {

class SearchMpiJob {
 public:
  SearchMpiJob();   // MPI_Init when launched as an MPI job
  ~SearchMpiJob();  // MPI_Finalize
  SearchMpiJob(const SearchMpiJob&) = delete;
  SearchMpiJob& operator=(const SearchMpiJob&) = delete;
  SearchRanks ranks() const;
  // After an error on one rank: ends every rank of the job with `code` (the others would wait at a
  // barrier for ever). Returns without MPI.
  void abort(int code) const;
  bool active() const { return active_; }

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1;
};

// True when this build has MPI.
bool search_mpi_built();

}  // namespace propopt
