// The subcommands of `propopt`. Each lives in its own cmd_<name>.cpp and registers itself on the
// CLI11 application; the callback throws propopt::UsageError / InputError / AnalysisError, which
// main() turns into a message on stderr and the exit code of exit_codes.hpp.
#pragma once

#include <CLI/CLI.hpp>

namespace propopt {

void register_conmin_command(CLI::App& app);     // conmin: the CONMIN port on problem files
void register_plate_command(CLI::App& app);      // fem: rectangular plate cases
void register_bem_command(CLI::App& app);        // bem: J sweep of a propeller
void register_analyze_command(CLI::App& app);    // coupled aeroelastic analysis, one point
void register_sweep_command(CLI::App& app);      // theta sweeps (Figs. 5-7)
void register_optimize_command(CLI::App& app);   // CONMIN on the coupled analysis (Tables 1-3)
void register_reproduce_command(CLI::App& app);  // everything the paper reports
void register_conmin_diff_command(CLI::App& app);  // compare two CONMIN printouts or traces
void register_study_command(CLI::App& app);      // the reproduction's unknowns: sensitivity

}  // namespace propopt
