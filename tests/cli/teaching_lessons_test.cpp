// The lessons of examples/ (each README states the numbers checked here, from the same command)
// and the teaching additions of `propopt conmin`: the verdict on the three misleading runs
// (Rosenbrock on the unit disk with finite differences stopping at f = 3.10, the
// two-bar truss ending at g1 = +3.2e-3 inside CTMIN, a wrong analytic gradient ending at
// f = 4.13) and on a genuine optimum, --check-gradients, --explain, history.json, --plot,
// "maximize" and equality constraints.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>

#include "cli_run.hpp"
#include "legacy_reference.hpp"

namespace {

using nlohmann::json;

struct Run {
  legacy::CliResult cli;
  json result, history;
  std::filesystem::path out;
};

// `propopt <command> --out <tmp>/out <extra>` and the result.json and history.json it wrote; the
// folder lives as long as `tmp`.
Run run(const legacy::TempDir& tmp, const std::string& command, const std::string& extra = "") {
  Run r;
  r.out = tmp / "out";
  r.cli = legacy::run_propopt(command + " --out " + legacy::quoted(r.out) + (extra.empty() ? "" : " " + extra));
  if (std::filesystem::exists(r.out / "result.json")) r.result = json::parse(legacy::read_text(r.out / "result.json"));
  if (std::filesystem::exists(r.out / "history.json")) r.history = json::parse(legacy::read_text(r.out / "history.json"));
  return r;
}

// `propopt conmin examples/<file> --out <tmp>/out <extra>`.
Run conmin(const legacy::TempDir& tmp, const std::string& file, const std::string& extra = "") {
  return run(tmp, "conmin examples/" + file, extra);
}

std::string kind(const Run& r) { return r.result["verdict"]["kind"].get<std::string>(); }
double final_obj(const Run& r) { return r.result["final"]["obj"].get<double>(); }
double final_x(const Run& r, std::size_t i) { return r.result["final"]["x"][i].get<double>(); }
double final_g(const Run& r, std::size_t j) { return r.result["final"]["g"][j].get<double>(); }
bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// --- the three misleading runs and a genuine optimum ----------------------------------------

// Rosenbrock on the unit disk from (-1.2, 1), finite differences: CONMIN stops after 5
// iterations at f = 3.0975 (the constrained optimum is 0.0457); the verdict: not an optimum.
TEST(MisleadingRun, RosenbrockOnTheDiskIsNotAnOptimum) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "08-not-an-optimum/rosenbrock_disk.json");
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output;
  EXPECT_NEAR(final_obj(r), 3.0975, 5e-4);
  EXPECT_NEAR(final_x(r, 0), -0.7597, 5e-5);  // lesson 08's README
  EXPECT_NEAR(final_x(r, 1), 0.5737, 5e-5);
  EXPECT_EQ(r.result["iterations"], 5);
  EXPECT_EQ(kind(r), "not_optimal");
  EXPECT_TRUE(contains(r.cli.output, "stopped because")) << r.cli.output;
  EXPECT_TRUE(contains(r.cli.output, "verdict: stopped, not an optimum")) << r.cli.output;
  EXPECT_TRUE(contains(r.cli.output, "the nearest constraint, g1 (disk), has g = -0.0938 and multiplier 0"))
      << r.cli.output;  // lesson 08's README
  EXPECT_FALSE(contains(r.cli.output.substr(0, r.cli.output.find("verdict:")), "converged")) << r.cli.output;
}

// Svanberg's two-bar truss with finite differences ends at g1 = +3.17e-3 (< CTMIN = 0.004, so
// CONMIN lists no violated constraint); the verdict: feasible within CTMIN, as CONMIN says, the
// strict violation beside it, and not an optimum (the optimum is f = 1.5087).
TEST(MisleadingRun, TwoBarTrussEndsFeasibleWithinCtminNotAnOptimum) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "08-not-an-optimum/two_bar_truss.json");
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output;
  EXPECT_NEAR(final_g(r, 0), 3.17e-3, 5e-5);
  EXPECT_NEAR(final_obj(r), 1.5040, 5e-5);  // lesson 08's README: after 6 iterations
  EXPECT_EQ(r.result["iterations"], 6);
  EXPECT_TRUE(r.result["violated_constraints"].empty());
  EXPECT_EQ(kind(r), "not_optimal");
  EXPECT_TRUE(contains(r.cli.output, "feasible within CONMIN's CTMIN = 0.004: g1 (stress in bar 1) = +0.00317 "
                                     "(strictly violated; lower CTMIN")) << r.cli.output;
  EXPECT_FALSE(r.result["verdict"]["success"].get<bool>());
}

// A wrong analytic gradient (d/dx1 of (1-x1)^2 written -(1-x1)) stops at f = 4.1271 after 4
// iterations; the verdict names the wrong entry.
TEST(MisleadingRun, WrongGradientIsNamed) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "08-not-an-optimum/wrong_gradient.json");
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output;
  EXPECT_NEAR(final_obj(r), 4.1271, 5e-4);
  EXPECT_EQ(kind(r), "not_optimal");
  EXPECT_TRUE(contains(r.result["verdict"]["text"].get<std::string>(), "the supplied gradient is wrong (df/dx1"));
  ASSERT_FALSE(r.result["verdict"]["wrong_gradients"].empty());
  EXPECT_EQ(r.result["verdict"]["wrong_gradients"][0]["variable"], "x1");
}

// Rosen-Suzuki with analytic gradients and CTMIN = 0.0005 ends at f = 6.0161 (optimum 6), a KKT
// point with the multipliers of g1 and g3 near the exact 1 and 2.
TEST(GenuineOptimum, RosenSuzukiIsAKktPoint) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "03-rosen-suzuki-push-off/theta_1.json");
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output;
  EXPECT_NEAR(final_obj(r), 6.0161, 5e-4);
  EXPECT_EQ(kind(r), "kkt_point");
  EXPECT_TRUE(contains(r.cli.output, "converged:")) << r.cli.output;
  EXPECT_EQ(r.result["verdict"]["text"].get<std::string>().rfind("KKT point within tolerance", 0), 0u);
  EXPECT_TRUE(r.result["verdict"]["success"].get<bool>());
  const auto& m = r.result["kkt"]["multipliers"];
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(m[0]["value"].get<double>(), 1.0, 0.1);
  EXPECT_NEAR(m[1]["value"].get<double>(), 2.0, 0.1);
}

// report.txt: the legacy text, then the verdict block.
TEST(Verdict, ReportEndsWithTheVerdictAfterTheLegacyText) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "08-not-an-optimum/two_bar_truss.json");
  const auto report = legacy::read_text(r.out / "report.txt");
  const auto at = report.find("\n\n     VERDICT (propopt");
  ASSERT_NE(at, std::string::npos);
  EXPECT_TRUE(contains(report.substr(0, at), "FINAL OPTIMIZATION INFORMATION"));
  EXPECT_TRUE(contains(report.substr(at), "feasible within CONMIN's CTMIN = 0.004: g1 (stress in bar 1) = +0.00317"));
}

// --- --check-gradients ----------------------------------------------------------------------

TEST(CheckGradients, WrongGradientIsExitTwoNamingTheEntryAndWritesNothing) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "08-not-an-optimum/wrong_gradient.json", "--check-gradients");
  EXPECT_EQ(r.cli.exit_code, 2) << r.cli.output;
  EXPECT_TRUE(contains(r.cli.output, "d(objective)/dx1: supplied")) << r.cli.output;
  EXPECT_FALSE(std::filesystem::exists(r.out));
}

TEST(CheckGradients, NoFailRunsAndRecordsEveryIterate) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "08-not-an-optimum/wrong_gradient.json", "--check-gradients=all --no-fail");
  EXPECT_EQ(r.cli.exit_code, 0) << r.cli.output;
  const auto text = legacy::read_text(r.out / "gradient-check.txt");
  EXPECT_TRUE(contains(text, "start point")) << text;
  EXPECT_TRUE(contains(text, "iteration 4")) << text;
  EXPECT_TRUE(contains(text, "WRONG")) << text;
}

TEST(CheckGradients, CorrectGradientsPass) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "01-rosenbrock-fletcher-reeves/fletcher_reeves.json", "--check-gradients=all");
  EXPECT_EQ(r.cli.exit_code, 0) << r.cli.output;
  EXPECT_FALSE(contains(r.cli.output, "WRONG")) << r.cli.output;
}

TEST(CheckGradients, NothingToCheckIsExitTwo) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "08-not-an-optimum/rosenbrock_disk.json", "--check-gradients");
  EXPECT_EQ(r.cli.exit_code, 2) << r.cli.output;
  EXPECT_TRUE(contains(r.cli.output, "supplies no gradient expression")) << r.cli.output;
}

// --- history.json and --explain -------------------------------------------------------------

// Every iteration's accepted trial point is where the iteration ended, and x_end = x_start +
// alpha*s for it; the first direction of an unconstrained run is steepest descent.
TEST(History, TrialPointsDirectionsAndSteps) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "01-rosenbrock-fletcher-reeves/fletcher_reeves.json");
  const auto& its = r.history["iterations"];
  ASSERT_EQ(its.size(), r.result["iterations"].get<std::size_t>() + 1);
  EXPECT_EQ(its[1]["direction"]["kind"], "steepest descent");
  bool conjugate = false;
  for (std::size_t k = 1; k < its.size(); ++k) {
    const auto& it = its[k];
    conjugate = conjugate || it["direction"]["kind"] == "conjugate (Fletcher-Reeves)";
    ASSERT_FALSE(it["trials"].empty()) << "iteration " << k;
    for (const auto& t : it["trials"]) {
      if (!t["accepted"].get<bool>()) continue;
      EXPECT_EQ(t["x"], it["x"]);
      for (std::size_t i = 0; i < 2; ++i)
        EXPECT_NEAR(it["start"]["x"][i].get<double>() + t["alpha"].get<double>() * it["direction"]["s"][i].get<double>(),
                    it["x"][i].get<double>(), 1e-9 * std::max(1.0, std::abs(it["x"][i].get<double>())));
    }
  }
  EXPECT_TRUE(conjugate);
}

TEST(Explain, NarratesFeasibleDirectionsPushOffAndTheVerdict) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "03-rosen-suzuki-push-off/theta_1.json", "--explain");
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output;
  const auto md = legacy::read_text(r.out / "explain.md");
  EXPECT_TRUE(contains(md, "## Iteration 1")) << md;
  EXPECT_TRUE(contains(md, "Direction: steepest descent")) << md;
  EXPECT_TRUE(contains(md, "Direction: feasible direction (Zoutendijk)")) << md;
  EXPECT_TRUE(contains(md, "push-off factors")) << md;
  EXPECT_TRUE(contains(md, "**accepted**")) << md;
  EXPECT_TRUE(contains(md, "## Why it stopped")) << md;
  EXPECT_TRUE(contains(md, "KKT point within tolerance")) << md;
  EXPECT_TRUE(contains(r.cli.output, "## Iteration 1")) << "explain is also printed";
}

// explain.md on an unconstrained problem started outside its bounds: the moved start and the
// legacy NFEASCT line in plain words (conmin/README.md, quirk 12.5).
TEST(Explain, SaysTheMovedStartAndTheNfeasctQuirk) {
  legacy::TempDir tmp("lesson");
  const auto file = tmp / "moved.json";
  std::ofstream(file) << R"({"name": "moved start", "variables": [{"name": "x1", "initial": 5, "lower": -2, "upper": 2},
    {"name": "x2", "initial": 0}], "objective": {"expression": "(x1 - 1)^2 + (x2 - 2)^2"}})";
  const auto r = run(tmp, "conmin " + legacy::quoted(file), "--explain");
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output;
  const auto md = legacy::read_text(r.out / "explain.md");
  EXPECT_TRUE(contains(md, "The start was outside its bounds: CONMIN moved x1 = 5 onto its upper bound 2")) << md;
  // Without constraints the legacy report always prints the NFEASCT line (NFEASCT unset = 0).
  EXPECT_TRUE(contains(md, "\"NFEASCT CONSECUTIVE ITERATIONS FAILED TO PRODUCE A   FEASIBLE DESIGN\"")) << md;
  EXPECT_TRUE(contains(md, "is a quirk of the legacy code, not a reason for the stop")) << md;
}

// --- the lessons ----------------------------------------------------------------------------

// Lesson 01: Fletcher-Reeves reaches f = 1.1e-6 in 21 iterations, steepest descent (ICNDIR = 1)
// stops at f = 0.0651 after 44, not an optimum.
TEST(Lesson01, FletcherReevesAgainstSteepestDescent) {
  legacy::TempDir a("lesson"), b("lesson");
  const auto fr = conmin(a, "01-rosenbrock-fletcher-reeves/fletcher_reeves.json");
  const auto sd = conmin(b, "01-rosenbrock-fletcher-reeves/steepest_descent.json");
  EXPECT_NEAR(final_obj(fr), 1.14e-6, 1e-8);
  EXPECT_EQ(fr.result["iterations"], 21);
  EXPECT_EQ(kind(fr), "kkt_point");
  EXPECT_NEAR(final_obj(sd), 0.0651, 1e-4);
  EXPECT_EQ(sd.result["iterations"], 44);
  EXPECT_EQ(kind(sd), "not_optimal");
  for (std::size_t k = 1; k < sd.history["iterations"].size(); ++k)
    EXPECT_EQ(sd.history["iterations"][k]["direction"]["kind"], "steepest descent");
}

// Lesson 02: the bound x1 <= 0.5 is active at (0.5, 0.25), f = 0.25 after 18 iterations, multiplier 1.
TEST(Lesson02, BoundIsActiveWithMultiplierOne) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "02-bounds/rosenbrock_bounded.json");
  EXPECT_NEAR(final_obj(r), 0.25, 1e-6);
  EXPECT_NEAR(final_x(r, 0), 0.5, 1e-9);
  EXPECT_NEAR(final_x(r, 1), 0.25, 1e-3);
  EXPECT_EQ(r.result["iterations"], 18);
  EXPECT_EQ(kind(r), "kkt_point");
  bool found = false;
  for (const auto& m : r.result["kkt"]["multipliers"])
    if (m["kind"] == "upper_bound" && m["index"] == 1) {
      found = true;
      EXPECT_NEAR(m["value"].get<double>(), 1.0, 0.01);
    }
  EXPECT_TRUE(found);
}

// Lesson 03: THETA 0.1, 1, 10 end at f = 6.0531, 6.0161, 6.2025 (11, 11, 21 iterations); THETA
// = 10 pushes off too far and fails the check.
TEST(Lesson03, PushOffFactor) {
  const std::tuple<const char*, double, int, const char*> cases[] = {
      {"theta_0.1", 6.0531, 11, "kkt_point"}, {"theta_1", 6.0161, 11, "kkt_point"}, {"theta_10", 6.2025, 21, "not_optimal"}};
  for (const auto& [file, f, iterations, verdict] : cases) {
    legacy::TempDir tmp("lesson");
    const auto r = conmin(tmp, std::string("03-rosen-suzuki-push-off/") + file + ".json");
    EXPECT_NEAR(final_obj(r), f, 1e-4) << file;
    EXPECT_EQ(r.result["iterations"], iterations) << file;
    EXPECT_EQ(kind(r), verdict) << file;
  }
}

// Lesson 03's note: the manual's own settings (reference/examples/manual_ex2_rosen_suzuki_gradients.json,
// default CTMIN = 0.004) end at f = 6.0066 with g3 = +0.0037: feasible within CTMIN, a KKT point.
TEST(Lesson03, ManualSettingsEndInsideCtmin) {
  legacy::TempDir tmp("lesson");
  const auto r = run(tmp, "conmin reference/examples/manual_ex2_rosen_suzuki_gradients.json");
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output;
  EXPECT_NEAR(r.result["final"]["obj"].get<double>(), 6.0066, 5e-5);
  EXPECT_NEAR(r.result["final"]["g"][2].get<double>(), 0.0037, 5e-5);
  EXPECT_EQ(r.result["verdict"]["kind"], "kkt_point");
  EXPECT_TRUE(contains(r.cli.output, "feasible within CONMIN's CTMIN = 0.004: g3 = +0.00366")) << r.cli.output;
}

// Lesson 04: the manual's three-bar truss ends after 7 iterations at x = (0.7785, 0.4308), f = 2.6328
// with g2 = +0.00253 (inside CTMIN: feasible for CONMIN and the verdict), not an optimum.
TEST(Lesson04, ThreeBarTruss) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "04-three-bar-truss/three_bar_truss.json");
  EXPECT_NEAR(final_obj(r), 2.6328, 1e-4);
  EXPECT_NEAR(final_g(r, 1), 0.00253, 1e-5);
  EXPECT_EQ(r.result["iterations"], 7);
  EXPECT_NEAR(final_x(r, 0), 0.7785, 5e-5);
  EXPECT_NEAR(final_x(r, 1), 0.4308, 5e-5);
  EXPECT_EQ(kind(r), "not_optimal");
  EXPECT_TRUE(contains(r.cli.output, "feasible within CONMIN's CTMIN = 0.004: g2 = +0.00253")) << r.cli.output;
}

// Lesson 05: default steps stop at f = 4.1311 (4 iterations), 20x larger at 4.2277, 1000x
// smaller reach 1.42e-4 (21 iterations).
TEST(Lesson05, FiniteDifferenceSteps) {
  legacy::TempDir a("lesson"), b("lesson"), c("lesson");
  EXPECT_NEAR(final_obj(conmin(a, "05-finite-difference-steps/default_step.json")), 4.1311, 1e-4);
  EXPECT_NEAR(final_obj(conmin(b, "05-finite-difference-steps/poor_step.json")), 4.2277, 1e-4);
  const auto small = conmin(c, "05-finite-difference-steps/small_step.json");
  EXPECT_NEAR(final_obj(small), 1.42e-4, 1e-6);
  EXPECT_EQ(small.result["iterations"], 21);
}

// Lesson 06: without scaling CONMIN stops after 10 iterations at x1 = 1738.5 (f = 0.0684), with
// NSCAL = 1 after 10 at x1 = 1998.0 (f = 5.1e-6); the verdict catches the first.
TEST(Lesson06, Scaling) {
  legacy::TempDir a("lesson"), b("lesson");
  const auto none = conmin(a, "06-scaling/nscal_0.json");
  const auto scaled = conmin(b, "06-scaling/nscal_1.json");
  EXPECT_EQ(none.result["iterations"], 10);
  EXPECT_EQ(scaled.result["iterations"], 10);
  EXPECT_NEAR(final_x(none, 0), 1738.5, 0.5);
  EXPECT_NEAR(final_obj(none), 0.0684, 1e-4);
  EXPECT_EQ(kind(none), "not_optimal");
  EXPECT_NEAR(final_x(scaled, 0), 1998.0, 0.5);
  EXPECT_NEAR(final_obj(scaled), 5.1e-6, 1e-7);
  EXPECT_EQ(kind(scaled), "kkt_point");
}

// Lesson 07: from (0.2, 0.3), both constraints violated, CONMIN reaches f = 2.0012 at
// (1.0003, 1.0003) in 5 iterations; the first direction is a feasible direction with violated
// constraints.
TEST(Lesson07, InfeasibleStart) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "07-infeasible-start/infeasible_start.json");
  EXPECT_NEAR(final_obj(r), 2.0012, 1e-4);
  EXPECT_NEAR(final_x(r, 0), 1.0003, 5e-5);
  EXPECT_NEAR(final_x(r, 1), 1.0003, 5e-5);
  EXPECT_EQ(r.result["iterations"], 5);
  EXPECT_EQ(kind(r), "kkt_point");
  EXPECT_GT(r.history["iterations"][1]["direction"]["violated_active"].get<int>(), 0);
}

// Lesson 09: the paper's Table 1 (max C_T, [0/90/theta]s, J = 0.8, beta75 = 25): theta =
// -23.05 deg, C_T = 0.08002 (metallic 0.07780) after 4 iterations and 17 analyses.
TEST(Lesson09, PlyAngleTable1) {
  legacy::TempDir tmp("lesson");
  const auto r = run(tmp, "optimize --objective max-CT --laminate \"[0/90/theta]s\" --J 0.8 --beta75 25");
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output;
  EXPECT_NEAR(r.result["optimum_deg"]["theta"].get<double>(), -23.05, 0.005);
  EXPECT_NEAR(r.result["optimum"]["CT"].get<double>(), 0.08002, 5e-6);
  EXPECT_NEAR(r.result["initial"]["CT"].get<double>(), 0.07780, 5e-6);
  EXPECT_EQ(r.result["iterations"], 4);
  EXPECT_EQ(r.result["analyses"], 17);
  // The verdict of the final point, as propopt conmin gives it (lesson 09's README).
  EXPECT_TRUE(contains(r.cli.output, "; verdict: ")) << r.cli.output;
  EXPECT_TRUE(r.result["verdict"].contains("success"));
  EXPECT_EQ(r.result["verdict"]["stop"].get<std::string>().rfind("converged", 0) == 0,
            r.result["verdict"]["success"].get<bool>());
}

// --- pictures, maximize, equality -----------------------------------------------------------

TEST(Plot, PathAndConvergenceImages) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "08-not-an-optimum/two_bar_truss.json", "--plot");
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output;
  if (contains(r.cli.output, "gnuplot not found")) GTEST_SKIP() << "no gnuplot";
  EXPECT_GT(std::filesystem::file_size(r.out / "path.png"), 10000u);
  EXPECT_GT(std::filesystem::file_size(r.out / "convergence.png"), 5000u);
}

// Legibility of path.png: the manual's three-bar truss has six constraints, but over the
// region drawn (the visited one, squared for equal scales: the areas share a unit) only g2, g4, g5
// and g6 change sign (g1 and g3 hold everywhere): the key names those, each with its infeasible
// side, and no constraint the picture does not show. The
// start and end markers are black (a coloured marker vanishes on a shading of its colour).
TEST(Plot, PathKeyNamesOnlyTheConstraintsItShows) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "04-three-bar-truss/three_bar_truss.json", "--plot");
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output;
  const std::string gp = legacy::read_text(r.out / "path.gp");
  for (const char* shown : {"title 'g2 = 0'", "title 'g2 > 0 (infeasible side)'", "title 'g4 = 0'",
                            "title 'g4 > 0 (infeasible side)'", "lc rgb 'black' title 'start'", "lc rgb 'black' title 'end'"})
    EXPECT_TRUE(contains(gp, shown)) << shown << "\n" << gp;
  for (const char* hidden : {"'g1 ", "'g3 "}) EXPECT_FALSE(contains(gp, hidden)) << hidden << "\n" << gp;
}

// Legibility of convergence.png: the violation axis reaches above the tolerance line (Rosen-Suzuki
// with THETA = 1: CTMIN 0.0005, which is also the verdict's tolerance: one line saying so),
// so it does not sit on the frame.
TEST(Plot, ConvergenceShowsTheToleranceLine) {
  legacy::TempDir tmp("lesson");
  const auto r = conmin(tmp, "03-rosen-suzuki-push-off/theta_1.json", "--plot");
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output;
  const std::string gp = legacy::read_text(r.out / "convergence.gp");
  const auto at = gp.find("set yrange [0:");
  ASSERT_NE(at, std::string::npos) << gp;
  EXPECT_GT(std::stod(gp.substr(at + 14)), 0.0005) << gp;
  EXPECT_TRUE(contains(gp, "0.0005 with lines dt 2")) << gp;
  EXPECT_TRUE(contains(gp, "CTMIN = 0.0005 (CONMIN and the verdict tolerate up to it)")) << gp;
  EXPECT_FALSE(contains(gp, "\nset logscale y")) << gp;  // f from 31 to 6: less than two decades
}

// Pictures a student can read: Fletcher-Reeves' f from 24 down to 1e-6 on a log axis;
// a violation of 1 at the start puts CTMIN = 0.004 on a log axis too; the disk's path.png with
// equal scales (x1, x2 share a unit: the circle is round), labelled contours, the file's constraint
// name in the key and the known optimum (0.7864, 0.6177) inside the window; the truss's two
// overlapping infeasible sides with a key entry of their own.
TEST(Plot, LogAxesEqualScalesLabelsNamesAndTheKnownOptimum) {
  legacy::TempDir a("lesson"), b("lesson"), c("lesson");
  const auto fr = conmin(a, "01-rosenbrock-fletcher-reeves/fletcher_reeves.json", "--plot");
  EXPECT_TRUE(contains(legacy::read_text(fr.out / "convergence.gp"), "set logscale y")) << fr.cli.output;
  const auto disk = conmin(b, "08-not-an-optimum/rosenbrock_disk.json", "--plot");
  const std::string conv = legacy::read_text(disk.out / "convergence.gp");
  EXPECT_TRUE(contains(conv, "largest violation (log; 0 drawn at 4e-05)")) << conv;
  EXPECT_TRUE(contains(conv, "known optimum f = 0.0457")) << conv;
  const std::string gp = legacy::read_text(disk.out / "path.gp");
  EXPECT_TRUE(contains(gp, "set size ratio -1")) << gp;
  EXPECT_TRUE(contains(gp, "set label 1 ")) << gp;
  EXPECT_TRUE(contains(gp, "title 'g1 (disk) > 0 (infeasible side)'")) << gp;
  EXPECT_TRUE(contains(gp, "title 'known optimum (f = 0.0457)'")) << gp;
  const std::string range = gp.substr(gp.find("set xrange ["));
  const double x0 = std::stod(range.substr(12)), x1 = std::stod(range.substr(range.find(':') + 1));
  EXPECT_LT(x0, 0.7864);
  EXPECT_GT(x1, 0.7864);
  const auto truss = conmin(c, "08-not-an-optimum/two_bar_truss.json", "--plot");
  EXPECT_TRUE(contains(legacy::read_text(truss.out / "path.gp"), "two or more g > 0 (infeasible sides overlap)"));
}

TEST(ProblemFile, MaximizeAndEquality) {
  legacy::TempDir tmp("lesson");
  const auto file = tmp / "p.json";
  // max 3 - (x1-2)^2 - (x2-1)^2 subject to x1 + x2 = 2: optimum f = 2.5 at (1.5, 0.5).
  std::ofstream(file) << R"J({"variables": [{"name": "x1", "initial": 0}, {"name": "x2", "initial": 0}],
    "objective": {"expression": "3 - (x1-2)^2 - (x2-1)^2", "gradient": ["-2*(x1-2)", "-2*(x2-1)"], "maximize": true},
    "constraints": [{"expression": "x1 + x2 - 2", "gradient": ["1", "1"], "linear": true, "equality": true}],
    "options": {"NFDG": 1, "ITMAX": 50}})J";
  const auto r = run(tmp, "conmin " + legacy::quoted(file));
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output;
  EXPECT_EQ(r.result["parameters"]["NCON"], 2);
  EXPECT_NEAR(r.result["maximized"]["f"].get<double>(), 2.5, 1e-2);
  EXPECT_NEAR(r.result["final"]["obj"].get<double>(), -r.result["maximized"]["f"].get<double>(), 0.0);
  EXPECT_NEAR(r.result["final"]["x"][0].get<double>(), 1.5, 2e-2);
  EXPECT_TRUE(contains(r.cli.output, "maximized f = -OBJ")) << r.cli.output;
}

}  // namespace
