// The command-line tool starts, lists its subcommands, and rejects an unknown one with exit code 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <sys/wait.h>

#include "cli_run.hpp"

namespace {
int run(const std::string& args, std::string* output = nullptr) {
  const legacy::CliResult r = legacy::run_propopt(args);
  if (output) *output = r.output;
  return r.exit_code;
}
}  // namespace

TEST(CommandLine, HelpListsEverySubcommand) {
  std::string out;
  EXPECT_EQ(run("--help", &out), 0);
  for (const char* sub : {"conmin", "plate", "bem", "analyze", "sweep", "optimize", "reproduce"})
    EXPECT_NE(out.find(sub), std::string::npos) << sub;
}

TEST(CommandLine, UnknownSubcommandIsBadInput) { EXPECT_EQ(run("no-such-command"), 2); }
