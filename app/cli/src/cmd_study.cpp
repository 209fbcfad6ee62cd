// propopt study sensitivity [CASE] --out DIR: every unknown of the reproduction varied one at a time
// over its documented range (app/studies/include/propopt/studies/paper/hypotheses.hpp), its effect on every published quantity
// (DIR/sensitivity.csv) and a tornado plot per table and objective (DIR/tornado_*.png).
// propopt study search [CASE] --space SPACE.json --out DIR: every combination of the space's
// hypotheses, fitted and scored on what it was not fitted to (app/studies/src/search/), on the threads
// of one process or the ranks of an MPI job (mpirun / srun).
#include <iostream>
#include <new>
#include <memory>

#include "propopt/base/errors.hpp"
#include "propopt/cli/case_options.hpp"
#include "propopt/cli/comma_list.hpp"
#include "propopt/cli/commands.hpp"
#include "propopt/common/printable.hpp"
#include "propopt/mpi/search_mpi.hpp"
#include "propopt/runtime/atomic_output.hpp"
#include "propopt/studies/paper/reproduce.hpp"
#include "propopt/studies/paper/sensitivity.hpp"
#include "propopt/studies/search/search.hpp"

namespace propopt {
namespace {

struct StudyArgs {
  CaseOptions case_options;
  std::string out, settings, variant;
  double table1_beta75 = 25.0;
  int threads = 0;
  bool no_figures = false, quiet = false;
};

void run_sensitivity_command(const StudyArgs& a) {
  SensitivitySettings s;
  s.case_source = a.case_options.source();
  s.settings = split_list(a.settings, "--settings");
  s.variant = a.variant;
  check_table1_beta75(a.table1_beta75);
  s.table1_beta75_deg = a.table1_beta75;
  s.threads = a.threads;
  if (!a.quiet) s.progress = [](const std::string& line) { std::cerr << "study sensitivity: " << line << std::endl; };
  OutputDir out(a.out);  // locks --out before the run; nothing reaches it before commit()
  const SensitivityResult result = run_sensitivity(s);
  for (const auto& w : write_sensitivity(result, a.out, !a.no_figures)) std::cerr << "study sensitivity: warning: " << propopt_common::printable(w) << '\n';
  out.commit();
  for (const auto& f : result.failures) std::cerr << "study sensitivity: not computed: " << propopt_common::printable(f) << '\n';
  std::cerr << "study sensitivity: " << result.rows.size() << " quantities in " << result.seconds << " s; " << propopt_common::printable(a.out)
            << "/sensitivity.csv\n";
}

struct SearchArgs {
  CaseOptions case_options;
  std::string out, space;
  double table1_beta75 = 25.0;
  int threads = 0, grid = 19, line = 61, null_draws = 10;
  std::uint64_t null_seed = 1;
  bool no_restart = false, no_reuse = false, resume = false, no_figures = false, quiet = false;
};

// The exit code main() gives each error (app/cli/src/main.cpp): an MPI job aborted by one rank ends
// with the code a single process would have.
int exit_code_of(const std::exception& e) {
  if (dynamic_cast<const InputError*>(&e)) return kExitInput;
  if (dynamic_cast<const AnalysisError*>(&e)) return kExitAnalysis;
  if (dynamic_cast<const OutputError*>(&e)) return kExitOutput;
  if (dynamic_cast<const std::bad_alloc*>(&e)) return kExitOutOfMemory;
  if (const auto* i = dynamic_cast<const Interrupted*>(&e)) return kExitSignalBase + i->signal;
  return kExitInternal;
}

void run_search_command(const SearchArgs& a) {
  const SearchMpiJob job;
  const SearchRanks ranks = job.ranks();
  SearchSettings s;
  s.case_source = a.case_options.source();
  s.space_file = a.space;
  s.out = a.out;
  check_table1_beta75(a.table1_beta75);
  s.run.table1_beta75_deg = a.table1_beta75;
  s.run.landscape_points = a.grid;
  s.run.line_points = a.line;
  s.run.restart_from_grid_best = !a.no_restart;
  s.run.reuse = !a.no_reuse;
  s.run.null.draws = a.null_draws;
  s.run.null.seed = a.null_seed;
  s.resume = a.resume;
  s.figures = !a.no_figures;
  s.threads = a.threads;
  if (!a.quiet) s.progress = [](const std::string& line) { std::cerr << "study search: " << propopt_common::printable(line) << std::endl; };
  try {
    const SearchOutcome r = run_search(s, ranks);
    for (const auto& w : r.plot_warnings) std::cerr << "study search: warning: " << propopt_common::printable(w) << '\n';
    if (r.wrote)
      std::cerr << "study search: " << r.combinations << " combinations (" << r.ok << " scored; " << r.from_journal
                << " from the journal, " << r.computed << " run by rank 0"
                << (r.reused ? ", " + std::to_string(r.reused) + " of them on the fits and analyses of another" : std::string())
                << ") in " << r.seconds << " s; " << propopt_common::printable(a.out) << "/search.csv, search.md\n";
  } catch (const InputError&) {
    throw;  // every rank reads the same inputs: all of them stop here, with exit 2
  } catch (const std::exception& e) {
    if (ranks.size > 1) {
      std::cerr << "study search: rank " << ranks.rank << ": " << propopt_common::printable(e.what()) << '\n';
      job.abort(exit_code_of(e));
    }
    throw;
  }
}

}  // namespace

void register_study_command(CLI::App& app) {
  auto* study = app.add_subcommand("study", "studies of the reproduction's unknowns");
  study->require_subcommand(1);
  auto args = std::make_shared<StudyArgs>();
  auto* cmd = study->add_subcommand("sensitivity", "each unknown varied one at a time; effect on every published quantity");
  args->case_options.add_to(*cmd, "");
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--settings", args->settings, "comma list of the settings to vary (default all)");
  cmd->add_option("--variant", args->variant, "baseline = this reproduce variant's case (its hypothesis and calibration)");
  cmd->add_option("--table1-beta75", args->table1_beta75, "beta75 of Table 1 in degrees (default 25)");
  cmd->add_option("--threads", args->threads, "worker threads (0 = the hardware's)");
  cmd->add_flag("--no-figures", args->no_figures, "no tornado images");
  cmd->add_flag("--quiet", args->quiet, "no progress lines");
  cmd->callback([args] { run_sensitivity_command(*args); });

  auto sargs = std::make_shared<SearchArgs>();
  auto* search = study->add_subcommand("search", "every combination of the hypotheses of SPACE.json, fitted, scored on what "
                                                 "it was not fitted to, against chance; threads and MPI ranks");
  sargs->case_options.add_to(*search, "");
  search->add_option("--space", sargs->space, "SPACE.json: settings and levels, fit stages, tables")->required();
  search->add_option("--out", sargs->out, "output folder (its journal <DIR>.journal is kept after the end, for --resume)")->required();
  search->add_option("--table1-beta75", sargs->table1_beta75, "beta75 of Table 1 in degrees (default 25)");
  search->add_option("--grid", sargs->grid, "landscape grid points per axis over -90..90 (default 19: 10 deg)");
  search->add_option("--line", sargs->line, "Table 1's line points over -90..90 (default 61: 3 deg)");
  search->add_option("--null-draws", sargs->null_draws, "random papers of the chance baseline (default 10; 0: none)");
  search->add_option("--null-seed", sargs->null_seed, "seed of the random papers (default 1)");
  search->add_option("--threads", sargs->threads, "worker threads per rank (0 = the hardware's); results do not depend on it");
  search->add_flag("--resume", sargs->resume, "continue the journal of an interrupted search (same inputs)");
  search->add_flag("--no-restart", sargs->no_restart, "do not restart CONMIN from the best grid point");
  search->add_flag("--no-reuse", sargs->no_reuse,
                   "each combination fits and analyses alone, even where another has the same analysis (same bytes, more work)");
  search->add_flag("--no-figures", sargs->no_figures, "no images");
  search->add_flag("--quiet", sargs->quiet, "no progress lines");
  search->callback([sargs] { run_search_command(*sargs); });
}

}  // namespace propopt
