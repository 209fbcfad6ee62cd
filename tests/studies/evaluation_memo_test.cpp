// The memo of a variant's analyses (app/studies/include/propopt/studies/optimize/evaluation_memo.hpp): a laminate analysed again at
// the same operating point gets the stored coefficients, which are the bits of a new analysis; a
// different operating point, or a ply angle of -0 instead of +0, is a new analysis. Case: the
// default proxy propeller, [0/90/theta1/theta2]s at Table 2's J = 0.5, beta75 = 15 deg.
#include <gtest/gtest.h>

#include "propopt/studies/optimize/optimize_analysis.hpp"
#include "propopt/studies/optimize/optimize_case.hpp"

namespace propopt {
namespace {

struct Table2 {
  OptimizationCase base = load_optimization_case(std::nullopt);
  CoupledAnalysis analysis{base.analysis_case};
  LaminateSpec laminate = base.analysis_case.stack("[0/90/theta1/theta2]s");
  OperatingCondition op{0.5, 15.0};
};

void expect_same_bits(const PropellerCoefficients& a, const PropellerCoefficients& b) {
  EXPECT_EQ(a.CT, b.CT);
  EXPECT_EQ(a.CP, b.CP);
  EXPECT_EQ(a.eta, b.eta);
}

TEST(EvaluationMemo, RepeatedLaminateIsTheBitsOfANewAnalysis) {
  const Table2 t;
  EvaluationMemo memo;
  const PlyEvaluator plain = ply_evaluator(t.analysis, t.laminate, t.op);
  const PlyEvaluator memoized = ply_evaluator(t.analysis, t.laminate, t.op, &memo);
  const std::vector<double> theta{-22.5, 30.0};
  const PropellerCoefficients first = memoized(theta);
  EXPECT_EQ(memo.hits(), 0u);
  const PropellerCoefficients again = memoized(theta);
  EXPECT_EQ(memo.hits(), 1u);
  expect_same_bits(again, first);
  expect_same_bits(first, plain(theta));
}

TEST(EvaluationMemo, OtherOperatingPointOrSignedZeroIsANewAnalysis) {
  const Table2 t;
  EvaluationMemo memo;
  (void)ply_evaluator(t.analysis, t.laminate, t.op, &memo)(std::vector<double>{0.0, 10.0});
  (void)ply_evaluator(t.analysis, t.laminate, OperatingCondition{0.8, 25.0}, &memo)(std::vector<double>{0.0, 10.0});
  (void)ply_evaluator(t.analysis, t.laminate, t.op, &memo)(std::vector<double>{-0.0, 10.0});
  EXPECT_EQ(memo.hits(), 0u);
}

// The landscape's evaluator at several points stores each point, and the single-point evaluator of
// an optimization then finds them: the grid's best point as a restart's first analysis.
TEST(EvaluationMemo, LandscapePointsServeTheOptimizations) {
  const Table2 t;
  EvaluationMemo memo;
  const OperatingCondition table3{0.8, 25.0};
  const auto both = ply_evaluator(t.analysis, t.laminate, {t.op, table3}, &memo)(std::vector<double>{40.0, -50.0});
  ASSERT_TRUE(both[0] && both[1]);
  const PropellerCoefficients at_table3 = ply_evaluator(t.analysis, t.laminate, table3, &memo)(std::vector<double>{40.0, -50.0});
  EXPECT_EQ(memo.hits(), 1u);
  expect_same_bits(at_table3, *both[1]);
  expect_same_bits(*both[0], ply_evaluator(t.analysis, t.laminate, t.op)(std::vector<double>{40.0, -50.0}));
}

}  // namespace
}  // namespace propopt
