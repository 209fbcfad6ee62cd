// propopt conmin-diff A B [--rtol R] [--atol T] [--ignore-driver-lines] [--compare-verdict]
// Compares two CONMIN printouts (the legacy report at any IPRINT level) or two call traces
// (reference calls.csv, propopt trace.csv) within a tolerance (library tools/conmin_diff): prints
// the first divergence and how many numbers differ. Exit codes: 0 the same within tolerance,
// 1 they differ, 2 bad input (unreadable file, not a printout or trace, kinds that differ, a
// tolerance that is negative or not finite).
#include <conmin_diff/conmin_diff.hpp>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/cli/commands.hpp"
#include "propopt/common/printable.hpp"
#include "propopt/formats/input_file.hpp"

namespace propopt {

namespace {

struct ConminDiffArguments {
  std::string a, b;
  conmin_diff::Tolerance tolerance;
  conmin_diff::PrintoutOptions options;
};

std::string read_input(const std::string& path, const char* which) {
  return read_input_file(path, which, limits::kMaxPrintoutBytes);
}

void run_conmin_diff_command(const ConminDiffArguments& args) {
  const auto& tol = args.tolerance;
  conmin_diff::Comparison c;
  try {
    conmin_diff::check_tolerance(tol);
    const std::string a = read_input(args.a, "A");
    const std::string b = read_input(args.b, "B");
    c = conmin_diff::compare(a, b, tol, args.options);
  } catch (const conmin_diff::InputError& e) {
    throw InputError(e.what());
  }
  std::cout << "propopt conmin-diff: A = " << propopt_common::printable(args.a) << ", B = " << propopt_common::printable(args.b) << " ("
            << (c.kind == conmin_diff::InputKind::trace ? "traces" : "printouts")
            << ", rtol " << tol.rtol << ", atol " << tol.atol << ")\n"
            << propopt_common::printable(conmin_diff::describe(c), true);
  // "They differ" is a result, not an error: exit 1 without the error message of main().
  if (!c.same()) throw InputsDiffer{};
}

}  // namespace

void register_conmin_diff_command(CLI::App& app) {
  auto args = std::make_shared<ConminDiffArguments>();
  auto* cmd = app.add_subcommand(
      "conmin-diff", "Compare two CONMIN printouts or two call traces within a tolerance");
  cmd->add_option("A", args->a, "first printout or trace (calls.csv / trace.csv)")->required();
  cmd->add_option("B", args->b, "second printout or trace")->required();
  cmd->add_option("--rtol", args->tolerance.rtol, "relative tolerance, finite and >= 0 (default 1e-10)");
  cmd->add_option("--atol", args->tolerance.atol,
                  "absolute tolerance for near-zero values, finite and >= 0 (default 1e-12)");
  cmd->add_flag("--ignore-driver-lines", args->options.ignore_driver_lines,
                "leave out the lines CONMIN does not write (the driver's titles and WRITEs); they "
                "are counted in the report");
  cmd->add_flag("--compare-verdict", args->options.compare_verdict,
                "compare propopt's VERDICT block too (left out by default)");
  cmd->callback([args] { run_conmin_diff_command(*args); });
}

}  // namespace propopt
