// propopt study sensitivity [CASE] --out DIR: every unknown of the reproduction varied one at a time
// over its documented range (app/studies/hypotheses.hpp), its effect on every published quantity
// (DIR/sensitivity.csv) and a tornado plot per table and objective (DIR/tornado_*.png).
#include <iostream>
#include <memory>

#include "atomic_output.hpp"
#include "case_options.hpp"
#include "comma_list.hpp"
#include "commands.hpp"
#include "errors.hpp"
#include "reproduce.hpp"
#include "sensitivity.hpp"
#include "propopt_common/printable.hpp"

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
  if (!a.case_options.case_file.empty()) s.case_file = a.case_options.case_file;
  s.case_overrides = a.case_options.settings();
  s.allow_large = a.case_options.allow_large;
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
}

}  // namespace propopt
