// propopt reproduce: everything the paper reports (Figs. 5-7 and the nine optimizations of
// Tables 1-3), for every hypothesis variant (variants.hpp: the proxy, the proxy calibrated to the
// paper's metallic values, ...), with DIR/comparison.csv, DIR/variants.csv, DIR/report.md, the
// figures and the objective landscapes.
#include <chrono>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "propopt/base/errors.hpp"
#include "propopt/cli/case_options.hpp"
#include "propopt/cli/comma_list.hpp"
#include "propopt/cli/commands.hpp"
#include "propopt/common/printable.hpp"
#include "propopt/runtime/atomic_output.hpp"
#include "propopt/studies/paper/reproduce.hpp"
#include "propopt/studies/sweep/sweep.hpp"

namespace propopt {
namespace {

struct ReproduceArgs {
  CaseOptions case_options;
  std::string out;
  std::string variants = "all";  // every variant of the catalogue
  std::string figures_for = "proxy,calibrated";
  std::string calibrate = "chord_scale,cd_scale";
  std::string tables = "1,2,3";
  double table1_beta75 = 25.0;
  int grid = 19;
  double flat_fraction = 0.25;
  int threads = 0;
  std::string sensitivity;  // --sensitivity[=VARIANT]; empty: not run
  bool no_sweep = false, no_figures = false, no_restart = false, quiet = false, no_constrained = false;
  bool timings = false;
};

// --timings: where the wall time went, per variant and phase, on the terminal and in
// DIR/timings.json ({"phases": [{"variant", "phase", "seconds"}], "seconds": total}).
void report_timings(const ReproductionResult& r, double total_seconds, const std::string& out) {
  nlohmann::json phases = nlohmann::json::array();
  std::cerr << "reproduce: timings (s wall)\n";
  auto line = [&](const std::string& variant, const PhaseTime& p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%9.3f", p.seconds);
    std::cerr << "reproduce:   " << buf << "  " << (variant.empty() ? "" : "[" + variant + "] ") << p.phase << '\n';
    phases.push_back({{"variant", variant}, {"phase", p.phase}, {"seconds", p.seconds}});
  };
  for (const auto& v : r.variants)
    for (const auto& p : v.timings) line(v.name, p);
  for (const auto& p : r.timings) line("", p);
  line("", {"total", total_seconds});
  OutputDir dir(out);
  dir.write("timings.json", nlohmann::json{{"phases", phases}, {"seconds", total_seconds}}.dump(2) + "\n");
  dir.commit();
}

void run_reproduce(const ReproduceArgs& a) {
  ReproduceSettings s;
  s.case_source = a.case_options.source();
  s.variants = split_list(a.variants, "--variants");
  s.figure_variants = split_list(a.figures_for, "--figures-for");
  s.calibration_parameters = split_list(a.calibrate, "--calibrate");
  s.tables = split_list(a.tables, "--tables");
  s.table1_beta75_deg = a.table1_beta75;
  s.landscape_points = a.grid;
  s.flat_fraction = a.flat_fraction;
  s.threads = a.threads;
  s.sweep = !a.no_sweep;
  s.constrained_study = !a.no_constrained;
  s.figures = !a.no_figures;
  s.restart_from_grid_best = !a.no_restart;
  if (!a.sensitivity.empty()) s.sensitivity_variant = a.sensitivity;
  if (!a.quiet) s.progress = [](const std::string& line) { std::cerr << "reproduce: " << propopt_common::printable(line) << std::endl; };
  const auto t0 = std::chrono::steady_clock::now();
  OutputDir out(a.out);  // locks --out before the run; nothing reaches it before commit()
  ReproductionResult result = run_reproduction(s);
  const auto warnings = write_reproduction(result, s, a.out);
  if (a.timings) report_timings(result, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), a.out);
  out.commit();
  for (const auto& w : warnings) std::cerr << "reproduce: warning: " << propopt_common::printable(w) << '\n';
  std::cerr << "reproduce: done in " << result.seconds << " s on " << result.threads << " threads; " << propopt_common::printable(a.out)
            << "/report.md and " << propopt_common::printable(a.out) << "/comparison.csv\n";
}

}  // namespace

void register_reproduce_command(CLI::App& app) {
  auto args = std::make_shared<ReproduceArgs>();
  auto* cmd = app.add_subcommand("reproduce", "everything the paper reports: Figs. 5-7, Tables 1-3, the comparison");
  args->case_options.add_to(*cmd, "");
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--variants", args->variants, "comma list of variants, or all (default all): " + variant_names());
  cmd->add_option("--calibrate", args->calibrate,
                  "named settings fitted to the paper's metallic values for the calibrated variant: chord_scale, "
                  "cd_scale, rpm (default chord_scale,cd_scale)");
  cmd->add_option("--figures-for", args->figures_for,
                  "variants whose sweeps and landscapes are drawn, or all (default proxy,calibrated)");
  cmd->add_option("--tables", args->tables, "which of the tables 1, 2, 3 to run (default all)");
  cmd->add_option("--table1-beta75", args->table1_beta75,
                  "beta75 of Table 1 in degrees (default 25: its initial values are Table 3's; the text says 15)");
  cmd->add_option("--grid", args->grid, "landscape grid points per axis over -90..90 (default 19: 10 deg)");
  cmd->add_option("--flat-fraction", args->flat_fraction,
                  "an optimization is \"flat\" when at least this fraction of its landscape is within CONMIN's "
                  "stopping threshold of the best, in (0, 1] (default 0.25)");
  cmd->add_option("--threads", args->threads, "worker threads (0 = the hardware's); results do not depend on it");
  cmd->add_flag("--sensitivity{calibrated}", args->sensitivity,
                "also run `propopt study sensitivity` around this variant (default calibrated): DIR/sensitivity.csv, "
                "DIR/tornado_*.png and report.md's Sensitivity section");
  cmd->add_flag("--no-sweep", args->no_sweep, "skip the Figs. 5-7 sweep");
  cmd->add_flag("--no-figures", args->no_figures, "no landscape images");
  cmd->add_flag("--no-restart", args->no_restart, "do not restart CONMIN from the best grid point");
  cmd->add_flag("--no-constrained", args->no_constrained,
                "skip the constrained study (min C_P at the metal blade's C_T and Tsai-Wu <= 1/1.5)");
  cmd->add_flag("--quiet", args->quiet, "no progress lines");
  cmd->add_flag("--timings", args->timings,
                "say where the wall time went (per variant and phase) at the end, also in DIR/timings.json");
  cmd->callback([args] { run_reproduce(*args); });
}

}  // namespace propopt
