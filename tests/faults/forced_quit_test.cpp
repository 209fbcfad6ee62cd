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

#include "cli_run.hpp"  // legacy::TempDir
#include "fault_run.hpp"
#include "propopt/runtime/atomic_output.hpp"
#include "propopt/runtime/interrupt.hpp"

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

namespace {

// A plate whose banded factorization (one LAPACK call, 3.3e10 operations, about 1.5 s on the
// development machine) is long next to the milliseconds the two signals take, and small enough
// (110 MB of band storage) to run in a test; its assembly before is a fraction of a second.
fs::path long_factorization_case(const fs::path& dir) {
  const fs::path file = dir / "plate-60x40.json";
  std::ofstream(file) << R"({ "geometry": {"length": 1.0, "width": 0.1, "thickness": 0.004},
  "material": {"E11": 153e9, "E22": 10.9e9, "G12": 5.9e9, "G13": 5.9e9, "G23": 3.759e9, "nu12": 0.3},
  "layup": [0, 90, 22.5, 22.5, 90, 0], "boundary": "clamped-root", "load": {"pressure": 10.0},
  "mesh": {"span_elements": 60, "chord_elements": 40} })";
  return file;
}

std::string contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos ? std::string() : "\"" + part + "\" not in:\n" + text;
}

}  // namespace

// Ctrl-C during the factorization: the first says the run stops at its next check (after the
// factorization); the second quits at once with 130, and the --out the run created is gone.
TEST(ForcedQuit, SecondCtrlCDuringAPlateFactorizationQuitsAtOnce) {
  const legacy::TempDir tmp("forced-quit-plate");
  const fs::path out = tmp / "out";
  faults::Propopt child({"plate", long_factorization_case(tmp.path()).string(), "--allow-large", "--out", out.string()});
  // --allow-large shows the phases on stderr: the factorization line comes just before the call.
  ASSERT_TRUE(faults::wait_until(child, [&] { return child.output().find("factorization") != std::string::npos; }))
      << child.output();
  child.signal(SIGINT);
  ASSERT_TRUE(faults::wait_until(child, [&] { return child.output().find("stopping at the next check") != std::string::npos; }))
      << child.output();
  child.signal(SIGINT);
  EXPECT_EQ(child.wait(), 128 + SIGINT) << child.output();
  EXPECT_EQ(contains(child.output(), "propopt: stopping at the next check; press Ctrl-C again to quit now\n"), "");
  EXPECT_EQ(contains(child.output(), "propopt: quit now on a second signal; removing the staged outputs, exit 130\n"), "");
  EXPECT_EQ(child.output().find("result.json"), std::string::npos) << "the solve must not have finished";
  EXPECT_FALSE(fs::exists(out)) << "the folder the run made must be gone";
}
