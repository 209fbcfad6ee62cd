// propopt plate CASE.json --out DIR [--modes N]: solves a rectangular FSDT plate and writes
// DIR/result.json (tip and centre deflections, tip twist; with --modes the N lowest natural
// frequencies too, and their shapes in DIR/modes.csv). The case is validated and solved before
// anything is written; the files are staged under temporary names and renamed (atomic_output.hpp).
#include <iostream>
#include <memory>

#include "atomic_output.hpp"
#include "commands.hpp"
#include "errors.hpp"
#include "input_ranges.hpp"
#include "plate_case.hpp"
#include "plate_modes.hpp"

namespace propopt {
namespace {

struct PlateOptions {
  std::string case_file;
  std::string out_dir;
  int modes = 0;  // 0: no modal analysis
  bool allow_large = false;
};

void run(const PlateOptions& o) {
  const PlateCase c = read_plate_case(o.case_file, o.allow_large);
  if (o.allow_large) std::cerr << "propopt plate: assembling and factoring " << c.span_elements * c.chord_elements
                                << " elements ..." << std::endl;
  const PlateResult r = solve_plate_case(c);
  auto result = plate_result_json(c, r);
  PlateModes modes;
  if (o.modes > 0) {
    modes = solve_plate_modes(c, o.modes);
    add_modes_json(result, modes);
  }
  OutputDir out(o.out_dir);
  out.write("result.json", result.dump(2) + "\n");
  if (o.modes > 0) out.write("modes.csv", mode_shapes_csv(modes));
  out.commit();
  std::cout << "propopt plate: " << r.nodes << " nodes, " << r.equations << " equations; w_tip_mid = " << r.w_tip_mid
            << " m, tip_twist = " << r.tip_twist_rad << " rad; wrote " << (out.path() / "result.json").string() << '\n';
  if (o.modes > 0)
    std::cout << "propopt plate: " << modes.modes.size() << " modes, f1 = " << modes.modes.front().frequency_hz << " Hz ("
              << fem::to_string(modes.modes.front().classification.kind) << "); wrote " << (out.path() / "modes.csv").string() << '\n';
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
                "solve a mesh whose band stiffness matrix needs more than the memory limit (README: Limits)");
  cmd->callback([opts] { run(*opts); });
}

}  // namespace propopt
