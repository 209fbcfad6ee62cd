// propopt bem CASE.json --out DIR: blade element analysis of a propeller over the case's J values.
// Writes DIR/performance.csv, DIR/stations.csv and DIR/performance.png (gnuplot). Everything is
// computed before anything is written; the files reach DIR all or nothing (atomic_output.hpp).
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/case_formats/bem_case.hpp"
#include "propopt/cli/commands.hpp"
#include "propopt/common/output_text.hpp"
#include "propopt/common/printable.hpp"
#include "propopt/plot/plot.hpp"
#include "propopt/runtime/atomic_output.hpp"
#include "propopt/studies/sweep/bem_sweep.hpp"

namespace propopt {
namespace {

namespace fs = std::filesystem;

struct BemOptions {
  std::string case_file;
  std::string out_dir;
  std::string inflow;  // overrides analysis.inflow when set
  int elements = 0;    // overrides analysis.elements when > 0
  bool no_plot = false;
};

void plot_performance(const BemSweep& sweep, const fs::path& png) {
  plot::LinePlot p;
  p.title = "Blade element analysis";
  p.x_label = "advance ratio J";
  p.y_label = "C_T, C_P";
  p.y2_label = "efficiency eta";
  plot::Curve ct{"C_T", sweep.J, {}, "linespoints", false, {}}, cp{"C_P", sweep.J, {}, "linespoints", false, {}},
      eta{"eta (right axis)", sweep.J, {}, "linespoints", true, {}};
  for (const auto& pt : sweep.points) {
    ct.y.push_back(pt.CT);
    cp.y.push_back(pt.CP);
    eta.y.push_back(pt.eta_meaningful ? pt.eta : std::numeric_limits<double>::quiet_NaN());
  }
  p.curves = {ct, cp, eta};
  plot::render(p, png);
}

void run(const BemOptions& o) {
  BemCase c = read_bem_case(o.case_file);
  if (!o.inflow.empty()) {
    try {
      c.analysis.inflow = bem::inflow_from_string(o.inflow);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("--inflow: ") + e.what());
    }
  }
  if (o.elements != 0) {
    if (o.elements < 1 || o.elements > kMaxBladeElements)
      throw InputError("--elements must be in 1.." + std::to_string(kMaxBladeElements) + " (got " + std::to_string(o.elements) + ")");
    c.analysis.elements = o.elements;
  }
  OutputDir out(o.out_dir);  // the inputs read: locks --out before the run; nothing reaches it before commit()
  const BemSweep sweep = run_bem_sweep(c);

  const fs::path dir(o.out_dir);
  propopt_common::OutputText perf, stations;
  write_performance_csv(perf, sweep);
  write_stations_csv(stations, sweep, c.propeller.radius());
  out.write("stations.csv", stations.str());
  out.write("performance.csv", perf.str());
  if (!o.no_plot) plot_performance(sweep, dir / "performance.png");
  out.commit();
  std::cout << "propopt bem: " << sweep.J.size() << " advance ratios, " << c.analysis.elements << " elements, inflow "
            << bem::to_string(c.analysis.inflow) << "; wrote " << propopt_common::printable((dir / "performance.csv").string()) << '\n';
}

}  // namespace

void register_bem_command(CLI::App& app) {
  auto opts = std::make_shared<BemOptions>();
  auto* cmd = app.add_subcommand("bem", "Blade element analysis of a propeller over the case's advance ratios J");
  cmd->add_option("case", opts->case_file, "case file (JSON: propeller, airfoil, operating, analysis)")->required();
  cmd->add_option("--out", opts->out_dir, "output folder (created if missing)")->required();
  cmd->add_option("--inflow", opts->inflow, "override analysis.inflow: kinematic | momentum");
  cmd->add_option("--elements", opts->elements, "override analysis.elements (number of blade elements)");
  cmd->add_flag("--no-plot", opts->no_plot, "do not run gnuplot");
  cmd->callback([opts] { run(*opts); });
}

}  // namespace propopt
