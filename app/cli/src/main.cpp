// propopt: the command-line tool. See README.md for the subcommands and their files.
#include <iostream>
#include <new>
#include <string>

#include <muParser.h>
#include <nlohmann/json.hpp>

#include "propopt/base/errors.hpp"
#include "propopt/cli/commands.hpp"
#include "propopt/common/printable.hpp"
#include "propopt/coupling/stop_check.hpp"
#include "propopt/runtime/blas_environment.hpp"
#include "propopt/runtime/interrupt.hpp"

using propopt_common::printable;

int main(int argc, char** argv) {
  propopt::exec_with_single_threaded_blas(argv);  // once, before anything: OpenBLAS without its pool
  CLI::App app{"propopt: ply-angle optimization of a composite propeller (Khan, Adams & Malik) "
               "with a faithful C++ port of CONMIN"};
  app.set_version_flag("--version", std::string("propopt ") + PROPOPT_VERSION);
  app.require_subcommand(1);
  // A usage error quotes the user's argument: shown with its control characters escaped.
  app.failure_message([](const CLI::App* a, const CLI::Error& e) {
    return printable(CLI::FailureMessage::simple(a, e), true);
  });
  propopt::register_conmin_command(app);
  propopt::register_plate_command(app);
  propopt::register_bem_command(app);
  propopt::register_analyze_command(app);
  propopt::register_sweep_command(app);
  propopt::register_optimize_command(app);
  propopt::register_reproduce_command(app);
  propopt::register_conmin_diff_command(app);
  propopt::register_study_command(app);
  propopt::install_signal_handlers();  // SIGINT/TERM/HUP: Interrupted at the next check; SIGXFSZ ignored
  propopt::set_stop_check(&propopt::throw_if_interrupted);  // the coupled analysis's long loops (stop_check.hpp)
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 uses exit code 0 for --help; every real usage error is bad input (2).
    const int code = app.exit(e);
    return code == 0 ? propopt::kExitOk : propopt::kExitInput;
  } catch (const propopt::InputsDiffer&) {
    return propopt::kExitInternal;  // conmin-diff: the files differ (1, as diff(1))
  } catch (const propopt::InputError& e) {
    std::cerr << "propopt: error: " << printable(e.what()) << '\n';
    return propopt::kExitInput;
  } catch (const propopt::AnalysisError& e) {
    std::cerr << "propopt: analysis failed: " << printable(e.what()) << '\n';
    return propopt::kExitAnalysis;
  } catch (const propopt::OutputError& e) {
    std::cerr << "propopt: output failed: " << printable(e.what()) << '\n';
    return propopt::kExitOutput;
  } catch (const propopt::Interrupted& e) {
    std::cerr << "propopt: " << printable(e.what()) << '\n';
    return propopt::kExitSignalBase + e.signal;
  } catch (const mu::Parser::exception_type& e) {
    // Fallback: every reader maps muparser's and nlohmann's errors to an InputError naming the
    // field; one that slipped through is still the user's input (2), never an internal error.
    std::cerr << "propopt: error: expression \"" << printable(e.GetExpr()) << "\": " << printable(e.GetMsg()) << '\n';
    return propopt::kExitInput;
  } catch (const nlohmann::json::exception& e) {
    std::cerr << "propopt: error: JSON input: " << printable(e.what()) << '\n';
    return propopt::kExitInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "propopt: out of memory\n";
    return propopt::kExitOutOfMemory;
  } catch (const std::exception& e) {
    std::cerr << "propopt: internal error: " << printable(e.what()) << '\n';
    return propopt::kExitInternal;
  }
  return propopt::kExitOk;
}
