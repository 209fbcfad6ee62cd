// The command-line tool starts, lists its subcommands, and rejects an unknown one with exit code 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace {
int run(const std::string& args, std::string* output = nullptr) {
  const std::string cmd = std::string(PROPOPT_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return -1;
  char buf[512];
  std::string out;
  while (fgets(buf, sizeof buf, pipe)) out += buf;
  const int status = pclose(pipe);
  if (output) *output = out;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

TEST(CommandLine, HelpListsEverySubcommand) {
  std::string out;
  EXPECT_EQ(run("--help", &out), 0);
  for (const char* sub : {"conmin", "plate", "bem", "analyze", "sweep", "optimize", "reproduce"})
    EXPECT_NE(out.find(sub), std::string::npos) << sub;
}

TEST(CommandLine, UnknownSubcommandIsBadInput) { EXPECT_EQ(run("no-such-command"), 2); }
