// propopt analyze and propopt sweep: outputs, exit codes, and no partial output on bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/wait.h>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;

int run(const std::string& args) { return legacy::run_propopt(args).exit_code; }

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("propopt-aeroelastic-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

std::vector<std::string> lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(AnalyzeCommand, WritesResultJsonWithTheIssuesFields) {
  const auto dir = fresh("analyze");
  ASSERT_EQ(run("analyze --values -22.5 --J 0.5 --beta75 15 --out " + dir.string()), 0);
  std::ifstream in(dir / "result.json");
  const auto j = nlohmann::json::parse(in);
  for (const char* k : {"CT", "CP", "eta", "converged", "passes", "twist_deg", "tip_twist_deg", "rigid", "metal", "mechanisms"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["twist_deg"].size(), 19u);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_GT(j["CT"].get<double>(), j["metal"]["CT"].get<double>());  // -22.5 washes in
  fs::remove_all(dir);
}

TEST(AnalyzeCommand, BadInputIsExitTwoWithoutOutput) {
  const auto dir = fresh("analyze-bad");
  EXPECT_EQ(run("analyze --laminate \"[0/90/theta\" --out " + dir.string()), 2);
  EXPECT_EQ(run("analyze --values 120 --out " + dir.string()), 2);
  EXPECT_EQ(run("analyze --J 1.0 --out " + dir.string()), 2);                            // no thrust
  EXPECT_EQ(run("analyze --chord-scale 0.6 --rpm 3000 --values -22.5 --out " + dir.string()), 2);  // diverges
  EXPECT_FALSE(fs::exists(dir / "result.json"));
  fs::remove_all(dir);
}

TEST(SweepCommand, WritesOneRowPerLaminateAndPointAndBothEndsOfTheta) {
  const auto dir = fresh("sweep");
  ASSERT_EQ(run("sweep --theta -90,0,90 --J 0.5 --beta75 15 --quiet --out " + dir.string()), 0);
  const auto rows = lines(dir / "sweep.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].rfind("theta_deg,J,beta75_deg,CT,CP,eta,converged,passes", 0), 0u);
  // theta = -90 and +90 are one laminate: identical numbers after the theta column.
  EXPECT_EQ(rows[1].substr(rows[1].find(',')), rows[3].substr(rows[3].find(',')));
  EXPECT_TRUE(fs::exists(dir / "fig5_CT.dat"));
  fs::remove_all(dir);
}

// The factorizations of a parallel sweep run on two threads at once with no lock (fem links a
// thread-safe LAPACK): the file is the one-thread file byte for byte, every time.
TEST(SweepCommand, TwoThreadsWriteTheOneThreadFileByteForByte) {
  const auto one = fresh("sweep-t1");
  const std::string args = "sweep --theta -90:90:15 --J 0.45,0.5 --beta75 15,25 --quiet --threads ";
  ASSERT_EQ(run(args + "1 --out " + one.string()), 0);
  const auto reference = lines(one / "sweep.csv");
  ASSERT_EQ(reference.size(), 1u + 13u * 2u * 2u);
  for (int round = 0; round < 3; ++round) {
    const auto two = fresh("sweep-t2-" + std::to_string(round));
    ASSERT_EQ(run(args + "2 --out " + two.string()), 0);
    EXPECT_EQ(lines(two / "sweep.csv"), reference) << "round " << round;
    fs::remove_all(two);
  }
  fs::remove_all(one);
}

TEST(SweepCommand, BadInputIsExitTwoWithoutPartialCsv) {
  const auto dir = fresh("sweep-bad");
  EXPECT_EQ(run("sweep --theta -100:90:10 --out " + dir.string()), 2);                 // outside [-90, 90]
  EXPECT_EQ(run("sweep --laminate \"[0/90/t1/t2]s\" --out " + dir.string()), 2);       // two variables
  EXPECT_EQ(run("sweep --theta 0 --J 0.5,1.2 --out " + dir.string()), 2);              // no thrust at 1.2
  EXPECT_EQ(run("sweep --theta -30,0 --J 0.5 --chord-scale 0.6 --rpm 3000 --out " + dir.string()), 2);  // diverges
  EXPECT_FALSE(fs::exists(dir / "sweep.csv"));
  fs::remove_all(dir);
}

}  // namespace
