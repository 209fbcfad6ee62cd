// propopt sweep: the theta sweeps of the paper's Figs. 5-7 -> DIR/sweep.csv and fig5/6/7 images.
#include <chrono>
#include <sstream>
#include <iomanip>
#include <iostream>

#include "propopt/base/errors.hpp"
#include "propopt/cli/case_options.hpp"
#include "propopt/cli/commands.hpp"
#include "propopt/common/output_text.hpp"
#include "propopt/common/printable.hpp"
#include "propopt/runtime/atomic_output.hpp"
#include "propopt/runtime/interrupt.hpp"
#include "propopt/runtime/progress.hpp"
#include "propopt/studies/sweep/sweep.hpp"

namespace propopt {
namespace {

struct SweepOptions {
  CaseOptions case_options;
  std::string out, theta = "-90:90:7.5", J, beta75;
  int threads = 0;
  bool keep_going = false, quiet = false;
};

std::string join(const std::vector<double>& v) {
  propopt_common::OutputText s;
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? "," : "") << v[i];
  return s.str();
}

void sweep(const SweepOptions& o) {
  const Case c = o.case_options.load();
  SweepSpec spec;
  spec.laminate = o.case_options.laminate.value_or(c.laminate.variables.size() == 1 ? c.laminate.text : "[0/90/theta]s");
  spec.theta_deg = parse_value_list(o.theta, "--theta");
  spec.J = o.J.empty() ? c.operating.J : parse_value_list(o.J, "--J");
  spec.beta75_deg = o.beta75.empty() ? std::vector<double>{c.default_condition().beta75_deg} : parse_value_list(o.beta75, "--beta75");
  spec.threads = o.threads;
  spec.keep_going = o.keep_going;
  spec.allow_large = o.case_options.allow_large;
  const auto start = std::chrono::steady_clock::now();
  // Under --allow-large a sweep may have millions of points: points done of total with the time
  // left (progress.hpp) instead of the plain count.
  Progress progress("propopt sweep", o.case_options.allow_large && !o.quiet);
  if (progress.enabled()) {
    spec.progress = [&progress, started = false](int done, int total) mutable {
      if (!started) progress.phase("analyses", total, "points");
      started = true;
      progress.update(done);
    };
  } else if (!o.quiet) {
    // Progress on stderr once the run has taken more than a second.
    spec.progress = [start](int done, int total) {
      if (std::chrono::steady_clock::now() - start < std::chrono::seconds(1) && done < total) return;
      std::cerr << "\rsweep: " << done << '/' << total << " points" << (done == total ? "\n" : "") << std::flush;
      set_progress_line_open(done != total);  // a signal's message then starts on a line of its own
    };
  }
  OutputDir out(o.out);  // the inputs read: locks --out before the run; nothing reaches it before commit()
  const CoupledAnalysis analysis(c);
  const SweepResult result = divergence_is_bad_input([&] { return run_sweep(analysis, spec); });
  progress.finish();
  const auto warnings = write_sweep_outputs(result, o.out);
  out.commit();
  for (const auto& w : warnings) std::cerr << "propopt sweep: warning: " << propopt_common::printable(w) << '\n';
  int failed = 0;
  for (const auto& r : result.rows) {
    if (r.converged) continue;
    ++failed;
    std::cerr << "propopt sweep: theta " << r.theta_deg << ", J " << r.J << ", beta75 " << r.beta75_deg << ": " << propopt_common::printable(r.error) << '\n';
  }
  std::cout << "sweep " << propopt_common::printable(spec.laminate) << ": theta " << o.theta << ", J " << join(spec.J) << ", beta75 "
            << join(spec.beta75_deg) << " at " << c.operating.rpm << " rpm: " << result.rows.size() << " rows, "
            << result.laminates_factored << " laminates factored, " << std::setprecision(3) << result.seconds << " s";
  if (failed) std::cout << ", " << failed << " rows not converged (converged = 0)";
  std::cout << "\nwrote " << propopt_common::printable((std::filesystem::path(o.out) / "sweep.csv").string()) << " and fig5_CT.png, fig6_CP.png, fig7_eta.png\n";
}

}  // namespace

void register_sweep_command(CLI::App& app) {
  auto opts = std::make_shared<SweepOptions>();
  auto* cmd = app.add_subcommand("sweep", "theta sweeps of Figs. 5-7 -> DIR/sweep.csv, fig5_CT.png, fig6_CP.png, fig7_eta.png");
  opts->case_options.add_to(*cmd, kLaminateHelp,
                            "run more sweep points than the limit, or a case whose blade mesh needs more than the "
                            "memory limit (docs/cli.md: Limits)");
  cmd->add_option("--out", opts->out, "output folder")->required();
  cmd->add_option("--theta", opts->theta, "ply angles, start:stop:step or a comma list, each in [-90, 90]")->capture_default_str();
  cmd->add_option("--J", opts->J, "advance ratios, comma list or range (default: operating.J of the case)");
  cmd->add_option("--beta75", opts->beta75, "blade angles at 0.75 R, deg (default: propeller.beta75_deg)");
  cmd->add_option("--threads", opts->threads, "worker threads (0: all cores)");
  cmd->add_flag("--keep-going", opts->keep_going, "write diverging points as rows with converged = 0 instead of failing");
  cmd->add_flag("--quiet", opts->quiet, "no progress on stderr");
  cmd->callback([opts] { sweep(*opts); });
}

}  // namespace propopt
