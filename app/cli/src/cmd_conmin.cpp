// propopt conmin PROBLEM.json --out DIR [--constants legacy|double] [--iprint N]
//                [--check-gradients[=all]] [--no-fail] [--explain] [--plot]
// Runs the CONMIN port on a problem file of expressions and writes DIR/trace.csv, DIR/result.json,
// DIR/report.txt and DIR/history.json (all or nothing; with --explain also explain.md, with
// --check-gradients gradient-check.txt, with --plot
// convergence.png and, for two variables, path.png). After the run, the verdict
// (conmin_verdict.hpp) checks the final point. Exit codes: 2 for a bad file or option, or a
// wrong gradient under --check-gradients (nothing written), 3 when a function turns NaN/Inf
// during the run (outputs written, reason "analysis failed").
#include <cmath>
#include <iostream>
#include <optional>
#include <string>

#include "conmin_lab/explain.hpp"
#include "conmin_lab/gradient_check.hpp"
#include "conmin_lab/history.hpp"
#include "conmin_lab/outputs.hpp"
#include "conmin_lab/pictures.hpp"
#include "conmin_lab/problem.hpp"
#include "conmin_lab/problem_run.hpp"
#include "conmin_lab/verdict.hpp"
#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/cli/commands.hpp"
#include "propopt/common/printable.hpp"
#include "propopt/runtime/atomic_output.hpp"
#include "propopt/runtime/progress.hpp"

namespace propopt {

namespace {

struct ConminArguments {
  std::string problem_file;
  std::string out;
  std::string constants = "legacy";
  int iprint = -1;  // -1: not given
  std::string check_gradients;  // "", "start" or "all"
  bool no_fail = false;
  bool explain = false;
  bool plot = false;
  bool allow_large = false;
};

// --check-gradients: at the start point before the run (a wrong gradient stops it: exit 2,
// nothing written) or, with "all", also at every iterate after it: `start` is the start point's
// check, to which the iterates' are appended (the whole check is printed again).
GradientCheck gradient_check(const ConminArguments& args, const ConminProblem& problem, const conmin::Summary* summary,
                             GradientCheck start = {}) {
  std::vector<std::vector<double>> points;
  std::vector<std::string> names;
  if (!summary) {
    points.push_back(problem.initial_in_bounds());
    names.push_back("start point");
  } else {
    for (const auto& h : summary->history)
      if (h.iter > 0) points.push_back(h.x), names.push_back("iteration " + std::to_string(h.iter));
  }
  GradientCheck check = std::move(start);
  GradientCheck more = check_gradients(problem, points, names);
  check.tolerance = more.tolerance;
  check.points.insert(check.points.end(), more.points.begin(), more.points.end());
  std::cout << propopt_common::printable(check.text(problem), true);
  if (!check.passed() && !args.no_fail)
    throw InputError("--check-gradients: the supplied gradients of " + args.problem_file +
                     " disagree with central differences (see above; --no-fail runs anyway)");
  return check;
}

void run_conmin_command(const ConminArguments& args) {
  LoaderSettings loader;
  loader.allow_large = args.allow_large;
  const auto problem = load_conmin_problem(args.problem_file, loader);  // InputError: nothing written
  OutputDir out(args.out);  // the inputs read: locks --out before the run; nothing reaches it before commit()
  ConminRunSettings settings;
  settings.constants = args.constants == "double" ? conmin::Constants::double_literals
                                                  : conmin::Constants::single_literals;
  if (args.iprint >= 0) settings.iprint = args.iprint;
  std::optional<GradientCheck> check;
  if (!args.check_gradients.empty()) check = gradient_check(args, problem, nullptr);
  // Under --allow-large a run may take long: its iterations of ITMAX (an upper bound: CONMIN
  // usually stops earlier, so the time left is at most the one shown) and requests on stderr.
  Progress progress("propopt conmin", args.allow_large);
  if (progress.enabled()) {
    settings.progress = [&progress, started = false](int iteration, int itmax, long requests) mutable {
      if (!started) progress.phase("CONMIN", itmax, "iterations of ITMAX");
      started = true;
      progress.update(iteration, std::to_string(requests) + " requests");
    };
  }
  const auto run = run_conmin_problem(problem, settings);
  progress.finish();
  if (args.check_gradients == "all") check = gradient_check(args, problem, &run.summary, std::move(*check));
  const auto& s = run.summary;
  const auto verdict = conmin_verdict(problem, s);
  const auto views = iteration_views(s, run.events);

  out.write("trace.csv", trace_csv(s, problem.ndv(), problem.ncon()));
  auto extra = verdict_json(problem, verdict);
  if (problem.maximize) extra["maximized"] = {{"f", -s.obj}, {"note", "CONMIN minimized OBJ = -f"}};
  out.write("result.json", result_json(problem, s, {args.problem_file, args.constants, run.iprint}, extra));
  out.write("report.txt", run.report + verdict_text(problem, verdict));
  out.write("history.json", history_json(problem, views));
  if (check) out.write("gradient-check.txt", check->text(problem));
  std::string explanation;
  if (args.explain) out.write("explain.md", explanation = explain_run(problem, s, views, verdict));
  if (args.plot)
    draw_conmin_pictures(problem, views, out.path(), std::abs(s.effective_options.ctmin),
                         verdict.tolerances.feasibility);
  out.commit();

  if (args.explain) std::cout << propopt_common::printable(explanation, true);
  std::cout << "propopt conmin: " << propopt_common::printable(problem.name) << ": " << propopt_common::printable(verdict.stop) << ", after " << s.iterations
            << " iterations, OBJ = " << fortran_es25_17(s.obj) << ", " << s.calls.size()
            << " requests; outputs in " << propopt_common::printable(args.out) << '\n'
            << (problem.maximize ? "maximized f = -OBJ = " + fortran_es25_17(-s.obj) + "\n" : std::string())
            << "verdict: " << propopt_common::printable(verdict.verdict.text) << '\n';
  if (s.reason == conmin::TerminationReason::analysis_failed)
    throw AnalysisError("a function of " + args.problem_file + " returned NaN or Inf at request " +
                        std::to_string(s.calls.size()) +
                        " (see the last row of trace.csv); result.json holds the last good design");
}

}  // namespace

void register_conmin_command(CLI::App& app) {
  auto args = std::make_shared<ConminArguments>();
  auto* cmd = app.add_subcommand("conmin", "Run CONMIN on a problem file of expressions (format: "
                                           "reference/conmin-legacy/*/problem.json)");
  cmd->add_option("problem", args->problem_file, "problem file (JSON): variables, objective, constraints, options")
      ->required();
  cmd->add_option("--out", args->out, "output folder for trace.csv, result.json, report.txt")->required();
  cmd->add_option("--constants", args->constants,
                  "legacy: single-precision literals widened as in the as-written Fortran; "
                  "double: the promoted (-fdefault-real-8) build")
      ->check(CLI::IsMember({"legacy", "double"}));
  cmd->add_option("--iprint", args->iprint,
                  "print level of report.txt in " + ranges::conmin_iprint.text() + " (default: the file's IPRINT, else 2)")
      ->check(CLI::Range(ranges::conmin_iprint.lo, ranges::conmin_iprint.hi));
  cmd->add_flag("--check-gradients{start}", args->check_gradients,
                "compare the file's gradient expressions with central differences at the start point "
                "(=all: also at every iterate); a wrong gradient is exit 2")
      ->check(CLI::IsMember({"start", "all"}));
  cmd->add_flag("--no-fail", args->no_fail, "with --check-gradients: report a wrong gradient but run anyway");
  cmd->add_flag("--explain", args->explain, "narrate each iteration in plain words (terminal and explain.md)");
  cmd->add_flag("--allow-large", args->allow_large,
                "run a problem whose CONMIN work arrays need more than the memory limit (docs/cli.md: Limits)");
  cmd->add_flag("--plot", args->plot, "draw convergence.png and, for two variables, path.png (gnuplot)");
  cmd->callback([args] { run_conmin_command(*args); });
}

}  // namespace propopt
