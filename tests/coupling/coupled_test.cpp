// The coupled loop of Fig. 2 on the default case (proxy Navy 5868-9, 2 blades, beta75 = 15 deg,
// 1000 rpm): what the coupling must satisfy, each with the number it was checked against.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "coupling_test_case.hpp"
#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/coupling/case_settings.hpp"

namespace propopt {
namespace {

using coupling_test::edited;  // the default case with typed edits

const CoupledAnalysis& analysis() {
  static const CoupledAnalysis a(coupling_test::default_case());
  return a;
}

std::vector<double> stack(double theta) { return {0, 90, theta, theta, 90, 0}; }

TEST(CoupledAnalysis, MetalBladeDeformsLittleAndStaysCloseToTheRigidBlade) {
  const auto r = analysis().run_metal({0.5, 15.0});
  EXPECT_TRUE(r.converged);
  EXPECT_LT(std::abs(r.tip_twist_deg), 0.25);           // measured 0.08 deg
  EXPECT_NEAR(r.CT / r.CT_rigid, 1.0, 0.02);             // measured +0.6 %
  EXPECT_NEAR(r.CP / r.CP_rigid, 1.0, 0.02);
  EXPECT_EQ(r.twist_deg.size(), 19u);                    // the paper's 19 blade elements
}

TEST(CoupledAnalysis, CompositeThrustFollowsTheSignOfTheCoupling) {
  // -theta washes in (nose-up, more thrust), +theta washes out; 0 has no coupling at all.
  const auto minus = analysis().run(stack(-22.5), {0.5, 15.0});
  const auto zero = analysis().run(stack(0.0), {0.5, 15.0});
  const auto plus = analysis().run(stack(30.0), {0.5, 15.0});
  EXPECT_GT(minus.CT, zero.CT);
  EXPECT_GT(zero.CT, plus.CT);
  EXPECT_GT(minus.tip_twist_deg, zero.tip_twist_deg);
  EXPECT_GT(zero.tip_twist_deg, plus.tip_twist_deg);
  // The composite blade is softer in torsion than the metal one: more nose-up offset twist.
  EXPECT_GT(zero.tip_twist_deg, 2.0 * analysis().run_metal({0.5, 15.0}).tip_twist_deg);
}

TEST(CoupledAnalysis, WithoutD16AndD26PlusAndMinusThetaTwistAlike) {
  // Only the transverse shear term A45 still changes sign with theta: measured 0.07 % of the twist.
  const auto a = analysis().run(stack(30.0), {0.5, 15.0}, RunOptions{true});
  const auto b = analysis().run(stack(-30.0), {0.5, 15.0}, RunOptions{true});
  EXPECT_NEAR(a.tip_twist_deg, b.tip_twist_deg, 2e-3 * a.tip_twist_deg);
  EXPECT_NEAR(a.CT, b.CT, 1e-4 * a.CT);
  // With the coupling, the same two laminates differ by far more (measured 0.44 vs 0.22 deg).
  const auto c = analysis().run(stack(30.0), {0.5, 15.0});
  const auto d = analysis().run(stack(-30.0), {0.5, 15.0});
  EXPECT_GT(d.tip_twist_deg - c.tip_twist_deg, 0.3 * a.tip_twist_deg);
}

TEST(CoupledAnalysis, MinusNinetyAndNinetyAreTheSameLaminate) {
  const double a = analysis().run(stack(-90.0), {0.5, 15.0}).CT, b = analysis().run(stack(90.0), {0.5, 15.0}).CT;
  EXPECT_NEAR(a, b, 1e-12 * a);  // round-off of cos(+-90 deg) only; the sweep maps -90 to 90
}

TEST(CoupledAnalysis, ElasticTwistScalesWithTheDynamicLoad) {
  // Twist ~ rho n^2 D^4 / stiffness: 1400 rpm against 1000 rpm is (1.4)^2 = 1.96, plus the
  // aerodynamic feedback of the nose-up twist.
  const Case fast = edited({{"operating.rpm", 1400.0}});
  const double ratio = CoupledAnalysis(fast).run(stack(0.0), {0.5, 15.0}).tip_twist_deg /
                       analysis().run(stack(0.0), {0.5, 15.0}).tip_twist_deg;
  EXPECT_GT(ratio, 1.96);
  EXPECT_LT(ratio, 1.96 * 1.15);
}

TEST(CoupledAnalysis, LoopConvergesAndReportsItsPasses) {
  const auto r = analysis().run(stack(-22.5), {0.45, 15.0});
  EXPECT_TRUE(r.converged);
  EXPECT_GE(r.passes, 2);
  EXPECT_LE(r.passes, 10);
  EXPECT_LT(r.loop_gain, 1.0);
  EXPECT_GT(r.seconds, 0.0);
}

TEST(CoupledAnalysis, NoThrustAtTheOperatingPointIsBadInput) {
  EXPECT_THROW(analysis().run(stack(0.0), {1.0, 15.0}), NoThrustError);  // rigid C_T = -0.031
}

TEST(CoupledAnalysis, DivergingBladeIsDivergenceError) {
  // chord x 0.6 (thinner, narrower blade) at 3000 rpm: the twist passes 30 deg.
  const Case c = edited({{"propeller.chord_scale", 0.6}, {"operating.rpm", 3000.0}});
  EXPECT_THROW(CoupledAnalysis(c).run(stack(-22.5), {0.5, 15.0}), DivergenceError);
}

TEST(CoupledAnalysis, FactoredStructureGivesTheSameResultAsANewRun) {
  const auto blade = analysis().structure(stack(45.0));
  EXPECT_DOUBLE_EQ(analysis().run(*blade, {0.55, 15.0}).CT, analysis().run(stack(45.0), {0.55, 15.0}).CT);
}

TEST(CoupledAnalysis, ConcurrentRunsGiveTheSerialNumbers) {
  std::vector<double> serial, parallel(8);
  for (int k = 0; k < 8; ++k) serial.push_back(analysis().run(stack(-80.0 + 20.0 * k), {0.5, 15.0}).CT);
  std::vector<std::thread> pool;
  for (int t = 0; t < 2; ++t)
    pool.emplace_back([&, t] {
      for (int k = t; k < 8; k += 2) parallel[static_cast<std::size_t>(k)] = analysis().run(stack(-80.0 + 20.0 * k), {0.5, 15.0}).CT;
    });
  for (auto& th : pool) th.join();
  EXPECT_EQ(serial, parallel);
}

}  // namespace
}  // namespace propopt
