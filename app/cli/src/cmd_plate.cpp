// propopt plate CASE.json --out DIR [--modes N]: solves a rectangular FSDT plate and writes
// DIR/result.json (tip and centre deflections, tip twist; with --modes the N lowest natural
// frequencies too, and their shapes in DIR/modes.csv). The case is validated and solved before
// anything is written; the files reach DIR all or nothing (atomic_output.hpp).
#include <iostream>
#include <memory>

#include <cstdio>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_limits.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/cli/commands.hpp"
#include "propopt/common/number_text.hpp"
#include "propopt/common/printable.hpp"
#include "propopt/runtime/atomic_output.hpp"
#include "propopt/runtime/progress.hpp"
#include "propopt/studies/plate/plate_case.hpp"
#include "propopt/studies/plate/plate_modes.hpp"

namespace propopt {
namespace {

struct PlateOptions {
  std::string case_file;
  std::string out_dir;
  int modes = 0;  // 0: no modal analysis
  bool allow_large = false;
};

// The solve's phases on the progress display: the assembly by elements, the factorization (one
// LAPACK call, no check inside: its time estimated from its operations when banded), the solution.
// `prefix` names the solve ("modes: " for the modal one, whose factorization is sparse).
fem::SolveMonitor progress_monitor(Progress& progress, const std::string& prefix, double factor_flops) {
  return [&progress, prefix, factor_flops](fem::SolvePhase phase, long done, long total) {
    using fem::SolvePhase;
    switch (phase) {
      case SolvePhase::assembly:
        if (done == 0) progress.phase(prefix + "assembly", static_cast<double>(total), "elements");
        else progress.update(static_cast<double>(done));
        break;
      case SolvePhase::factorization:
        if (done == 0) {
          const std::string note =
              propopt_common::formatted(factor_flops, propopt_common::significant(2)) + " operations";
          progress.phase(prefix + "factorization", 1, "", factor_flops / limits::kRoughFlopsPerSecond,
                         factor_flops > 0 ? note : "");
        }
        break;
      case SolvePhase::solution:
        if (done == 0) progress.phase(prefix + "solution", 1);
        break;
      case SolvePhase::eigen_iteration:
        if (done == 1) progress.phase(prefix + "Lanczos iteration", 0, "steps");
        else progress.update(static_cast<double>(done));
        break;
    }
  };
}

void run(const PlateOptions& o) {
  const PlateCase c = read_plate_case(o.case_file, o.allow_large);
  if (o.modes > 0)
    limits::check_work_bytes(limits::plate_modes_bytes(c.span_elements, c.chord_elements, o.modes),
                             "--modes " + std::to_string(o.modes) + " of the " + std::to_string(c.span_elements) + " x " +
                                 std::to_string(c.chord_elements) + " mesh: the Lanczos basis",
                             o.allow_large);
  Progress progress("propopt plate", o.allow_large);  // a display only under --allow-large
  const bool banded = c.settings.solver == fem::PlateSettings::Solver::banded_lapack;
  OutputDir out(o.out_dir);  // the inputs read: locks --out before the run; nothing reaches it before commit()
  const PlateResult r = solve_plate_case(c, progress.enabled() ? progress_monitor(progress, "", banded ? plate_factor_flops(c) : 0)
                                                              : fem::SolveMonitor{});
  auto result = plate_result_json(c, r);
  PlateModes modes;
  if (o.modes > 0) {
    modes = solve_plate_modes(c, o.modes, progress.enabled() ? progress_monitor(progress, "modes: ", 0) : fem::SolveMonitor{});
    add_modes_json(result, modes);
  }
  out.write("result.json", result.dump(2) + "\n");
  if (o.modes > 0) out.write("modes.csv", mode_shapes_csv(modes));
  progress.finish();
  out.commit();
  std::cout << "propopt plate: " << r.nodes << " nodes, " << r.equations << " equations; w_tip_mid = " << r.w_tip_mid
            << " m, tip_twist = " << r.tip_twist_rad << " rad; wrote " << propopt_common::printable((out.path() / "result.json").string()) << '\n';
  if (o.modes > 0)
    std::cout << "propopt plate: " << modes.modes.size() << " modes, f1 = " << modes.modes.front().frequency_hz << " Hz ("
              << fem::to_string(modes.modes.front().classification.kind) << "); wrote " << propopt_common::printable((out.path() / "modes.csv").string()) << '\n';
}

}  // namespace

void register_plate_command(CLI::App& app) {
  auto opts = std::make_shared<PlateOptions>();
  auto* cmd = app.add_subcommand("plate", "Solve a rectangular FSDT laminated plate (9-node elements) from a case file");
  cmd->add_option("case", opts->case_file,
                  "case file (JSON: geometry, material, layup of " + ranges::plate_plies.text() + " angles in " +
                      ranges::plate_ply_angle_deg.text() + " deg, boundary, load, mesh of " +
                      ranges::plate_mesh_elements.text() + " span and chord elements)")
      ->required();
  cmd->add_option("--out", opts->out_dir, "output folder (created if missing); writes result.json")->required();
  cmd->add_option("--modes", opts->modes,
                  "also the N lowest natural frequencies (result.json frequencies_hz) and mode shapes (modes.csv); "
                  "needs material.density")
      ->check(CLI::Range(ranges::plate_modes.lo, ranges::plate_modes.hi));
  cmd->add_flag("--allow-large", opts->allow_large,
                "solve a mesh whose band stiffness matrix needs more than the memory limit (docs/cli.md: Limits)");
  cmd->callback([opts] { run(*opts); });
}

}  // namespace propopt
