// A second signal while the first is pending quits at once (interrupt.hpp, quit_cleanup.hpp):
// exit 128+N, one line on stderr for each signal, and --out as it was before the run: the staging
// folder with whatever was staged in it, and the folders the run created, are gone. In-process
// runs go through a death test (the forced quit ends the process); the last test sends the two
// signals to the real executable during a long plate factorization, which makes no check.
#include <gtest/gtest.h>

#include <signal.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "atomic_output.hpp"
#include "cli_run.hpp"  // legacy::TempDir
#include "fault_run.hpp"
#include "interrupt.hpp"

namespace fs = std::filesystem;

namespace {

// In the death-test child: a run that has staged files (one in a sub-folder) and a process-local
// gnuplot-like file made by name in its staging, then two Ctrl-C.
void staged_run_then_two_signals(const fs::path& out, int signal_number) {
  propopt::install_signal_handlers();
  propopt::OutputDir dir(out);
  dir.write("sweep.csv", "theta,CT\n0,0.1\n");
  dir.write("histories/a.csv", "k,f\n0,1\n");
  std::ofstream(propopt::OutputDir::staging_folder(out / "figures") / "fig5_CT.png") << "not yet a picture";
  ::raise(signal_number);  // the first: the flag only (the run would stop at its next check)
  ::raise(signal_number);  // the second: quits here
  std::exit(0);             // never reached
}

}  // namespace

// --out did not exist (nor the folder above it): after the forced quit neither does.
TEST(ForcedQuit, SecondSignalRemovesTheStagingAndTheFoldersTheRunCreated) {
  const legacy::TempDir tmp("forced-quit-new");
  const fs::path out = tmp / "new" / "out";
  EXPECT_EXIT(staged_run_then_two_signals(out, SIGINT), testing::ExitedWithCode(128 + SIGINT),
              "stopping at the next check; press Ctrl-C again to quit now\n"
              "propopt: quit now on a second signal; removing the staged outputs, exit 130");
  EXPECT_FALSE(fs::exists(tmp / "new")) << "the folders the run made must go with it";
}

// --out held an earlier result and a user's file: exactly those remain (no staging, nothing new).
TEST(ForcedQuit, SecondSignalIntoAnEarlierFolderLeavesItAsItWas) {
  const legacy::TempDir tmp("forced-quit-earlier");
  const fs::path out = tmp / "out";
  fs::create_directories(out / "histories");
  std::ofstream(out / "sweep.csv") << "an earlier result";
  std::ofstream(out / "notes.txt") << "the user's own file";
  const faults::Listing before = faults::listing(out);
  EXPECT_EXIT(staged_run_then_two_signals(out, SIGTERM), testing::ExitedWithCode(128 + SIGTERM), "exit 143");
  EXPECT_EQ(faults::listing(out), before);
}
