// `propopt study search [CASE] --space SPACE.json --out DIR`: the paper's model as a search. Every
// combination of the space (search_space.hpp) is run (search_run.hpp) on this process's share of
// the combinations, spread over the ranks of an MPI job and the threads of each rank; each finished
// combination goes to the journal (search_journal.hpp); rank 0 then reads every record back, scores
// them (search_scores.hpp, search_select.hpp) and writes DIR (search_write.hpp). The output bytes do
// not depend on the number of ranks or threads, nor on whether the run was resumed.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "propopt/coupling/case_settings.hpp"
#include "propopt/studies/search/search_run.hpp"

namespace propopt {

// The job's processes: this one's rank among `size`, and a barrier over all of them (a no-op
// without MPI). The studies library knows nothing of MPI (app/cli/search_mpi.* does).
struct SearchRanks {
  int rank = 0, size = 1;
  std::function<void()> barrier = [] {};
};

struct SearchSettings {
  CaseSource case_source;  // the case file, the command line's overrides, --allow-large
  std::filesystem::path paper_tables = default_paper_tables_path();
  std::filesystem::path space_file;
  std::filesystem::path out;
  SearchRunSettings run;
  bool resume = false;
  bool figures = true;
  int threads = 0;                                 // per rank; 0 = the hardware's
  std::function<void(const std::string&)> progress;
};

struct SearchOutcome {
  std::size_t combinations = 0, computed = 0, from_journal = 0;  // computed: by this rank in this run
  std::size_t ok = 0;                                            // rank 0: combinations with a score
  std::size_t reused = 0;  // computed here with the fits and analysis of another (search_reuse.hpp)
  double seconds = 0.0;
  std::vector<std::string> plot_warnings;
  bool wrote = false;                                            // rank 0 wrote DIR
};

// InputError (exit 2) for a bad space, case or option, or a journal of other inputs.
SearchOutcome run_search(const SearchSettings& settings, const SearchRanks& ranks);

}  // namespace propopt
