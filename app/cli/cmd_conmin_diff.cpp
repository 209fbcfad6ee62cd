// propopt conmin-diff A B [--rtol R] [--atol T]
// Compares two CONMIN printouts (the legacy report at any IPRINT level) or two call traces
// (reference calls.csv, propopt trace.csv) within a tolerance (library tools/conmin_diff): prints
// the first divergence and how many numbers differ. Exit codes: 0 the same within tolerance,
// 1 they differ, 2 bad input (unreadable file, not a printout or trace, kinds that differ).
#include <conmin_diff/conmin_diff.hpp>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "errors.hpp"
#include "input_file.hpp"
#include "input_ranges.hpp"
#include "propopt_common/printable.hpp"

namespace propopt {

namespace {

struct ConminDiffArguments {
  std::string a, b;
  double rtol = 1e-10;
  double atol = 1e-12;
};

std::string read_input(const std::string& path, const char* which) {
  return read_input_file(path, which, limits::kMaxPrintoutBytes);
}

void run_conmin_diff_command(const ConminDiffArguments& args) {
  if (!(args.rtol >= 0) || !(args.atol >= 0))
    throw InputError("--rtol and --atol must be >= 0 (got " + number_text(args.rtol) + ", " +
                     number_text(args.atol) + ")");
  const std::string a = read_input(args.a, "A");
  const std::string b = read_input(args.b, "B");
  conmin_diff::Comparison c;
  try {
    c = conmin_diff::compare(a, b, {args.rtol, args.atol});
  } catch (const conmin_diff::InputError& e) {
    throw InputError(e.what());
  }
  std::cout << "propopt conmin-diff: A = " << propopt_common::printable(args.a) << ", B = " << propopt_common::printable(args.b) << " ("
            << (c.kind == conmin_diff::InputKind::trace ? "traces" : "printouts")
            << ", rtol " << args.rtol << ", atol " << args.atol << ")\n"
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
  cmd->add_option("--rtol", args->rtol, "relative tolerance (default 1e-10)");
  cmd->add_option("--atol", args->atol, "absolute tolerance, for near-zero values (default 1e-12)");
  cmd->callback([args] { run_conmin_diff_command(*args); });
}

}  // namespace propopt
