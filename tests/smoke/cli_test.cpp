// The command-line tool starts, lists its subcommands, and rejects an unknown one with exit code 2.
#include <gtest/gtest.h>

#include <string>

#include "cli_run.hpp"

TEST(CommandLine, HelpListsEverySubcommand) {
  std::string out;
  EXPECT_EQ(run_propopt("--help", &out), 0);
  for (const char* sub : {"conmin", "plate", "bem", "analyze", "sweep", "optimize", "reproduce"})
    EXPECT_NE(out.find(sub), std::string::npos) << sub;
}

TEST(CommandLine, UnknownSubcommandIsBadInput) { EXPECT_EQ(run_propopt("no-such-command"), 2); }
