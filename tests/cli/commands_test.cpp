// propopt analyze and propopt sweep: outputs, exit codes, and no partial output on bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(AnalyzeCommand, WritesResultJsonWithTheIssuesFields) {
  const legacy::TempDir tmp("analyze");
  const auto dir = tmp / "out";
  ASSERT_EQ(run_propopt("analyze --values -22.5 --J 0.5 --beta75 15 --out " + dir.string()), 0);
  std::ifstream in(dir / "result.json");
  const auto j = nlohmann::json::parse(in);
  for (const char* k : {"CT", "CP", "eta", "converged", "passes", "twist_deg", "tip_twist_deg", "rigid", "metal", "mechanisms"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["twist_deg"].size(), 19u);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_GT(j["CT"].get<double>(), j["metal"]["CT"].get<double>());  // -22.5 washes in
}

TEST(AnalyzeCommand, BadInputIsExitTwoWithoutOutput) {
  const legacy::TempDir tmp("analyze-bad");
  const auto dir = tmp / "out";
  EXPECT_EQ(run_propopt("analyze --laminate \"[0/90/theta\" --out " + dir.string()), 2);
  EXPECT_EQ(run_propopt("analyze --values 120 --out " + dir.string()), 2);
  EXPECT_EQ(run_propopt("analyze --J 1.0 --out " + dir.string()), 2);                            // no thrust
  EXPECT_EQ(run_propopt("analyze --chord-scale 0.6 --rpm 3000 --values -22.5 --out " + dir.string()), 2);  // diverges
  EXPECT_FALSE(fs::exists(dir / "result.json"));
}

TEST(SweepCommand, WritesOneRowPerLaminateAndPointAndBothEndsOfTheta) {
  const legacy::TempDir tmp("sweep");
  const auto dir = tmp / "out";
  ASSERT_EQ(run_propopt("sweep --theta -90,0,90 --J 0.5 --beta75 15 --quiet --out " + dir.string()), 0);
  const auto rows = lines(dir / "sweep.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].rfind("theta_deg,J,beta75_deg,CT,CP,eta,converged,passes", 0), 0u);
  // theta = -90 and +90 are one laminate: identical numbers after the theta column.
  EXPECT_EQ(rows[1].substr(rows[1].find(',')), rows[3].substr(rows[3].find(',')));
  EXPECT_TRUE(fs::exists(dir / "fig5_CT.dat"));
}

// The factorizations of a parallel sweep run on two threads at once with no lock (fem links a
// thread-safe LAPACK): the file is the one-thread file byte for byte, every time.
TEST(SweepCommand, TwoThreadsWriteTheOneThreadFileByteForByte) {
  const legacy::TempDir one_tmp("sweep-t1");
  const auto one = one_tmp / "out";
  const std::string args = "sweep --theta -90:90:15 --J 0.45,0.5 --beta75 15,25 --quiet --threads ";
  ASSERT_EQ(run_propopt(args + "1 --out " + one.string()), 0);
  const auto reference = lines(one / "sweep.csv");
  ASSERT_EQ(reference.size(), 1u + 13u * 2u * 2u);
  for (int round = 0; round < 3; ++round) {
    const legacy::TempDir two_tmp("sweep-t2-" + std::to_string(round));
    const auto two = two_tmp / "out";
    ASSERT_EQ(run_propopt(args + "2 --out " + two.string()), 0);
    EXPECT_EQ(lines(two / "sweep.csv"), reference) << "round " << round;
  }
}

TEST(SweepCommand, BadInputIsExitTwoWithoutPartialCsv) {
  const legacy::TempDir tmp("sweep-bad");
  const auto dir = tmp / "out";
  EXPECT_EQ(run_propopt("sweep --theta -100:90:10 --out " + dir.string()), 2);                 // outside [-90, 90]
  EXPECT_EQ(run_propopt("sweep --laminate \"[0/90/t1/t2]s\" --out " + dir.string()), 2);       // two variables
  EXPECT_EQ(run_propopt("sweep --theta 0 --J 0.5,1.2 --out " + dir.string()), 2);              // no thrust at 1.2
  EXPECT_EQ(run_propopt("sweep --theta -30,0 --J 0.5 --chord-scale 0.6 --rpm 3000 --out " + dir.string()), 2);  // diverges
  EXPECT_FALSE(fs::exists(dir / "sweep.csv"));
}

}  // namespace
