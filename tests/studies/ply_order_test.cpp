// The ply-order hypothesis (reference/ASSUMPTIONS.md, "Model hypotheses"): the paper's [0/90/theta]s
// read with the first listed ply on the outer face, or from the mid-plane out. Each reading is
// checked against the laminate written out in full, ply by ply from the bottom face.
#include <gtest/gtest.h>

#include <vector>

#include "propopt/base/errors.hpp"
#include "propopt/coupling/laminate_spec.hpp"
#include "propopt/coupling/ply_order.hpp"

namespace propopt {
namespace {

const double kTheta[] = {30.0};

// Outer face first: [0/90/theta]s is 0/90/theta/theta/90/0, i.e. itself.
TEST(PlyOrder, OuterFirstIsTheStackAsWritten) {
  const auto read = with_ply_order(parse_laminate("[0/90/theta]s"), PlyOrder::outer_first);
  const std::vector<double> written_out{0, 90, 30, 30, 90, 0};
  EXPECT_EQ(read.ply_angles(kTheta), written_out);
  EXPECT_EQ(read.ply_angles(kTheta), parse_laminate("[0/90/theta]s").ply_angles(kTheta));
}

// Mid-plane first: the same text is theta/90/0/0/90/theta, i.e. [theta/90/0]s read outer-first.
TEST(PlyOrder, MidplaneFirstEqualsTheReversedStackReadOuterFirst) {
  const auto read = with_ply_order(parse_laminate("[0/90/theta]s"), PlyOrder::midplane_first);
  const std::vector<double> written_out{30, 90, 0, 0, 90, 30};
  EXPECT_EQ(read.ply_angles(kTheta), written_out);
  EXPECT_EQ(read.ply_angles(kTheta), parse_laminate("[theta/90/0]s").ply_angles(kTheta));
}

// Two variables keep their order (theta1 stays the first design variable): [0/90/theta1/theta2]s
// from the mid-plane out is theta2/theta1/90/0/0/90/theta1/theta2.
TEST(PlyOrder, MidplaneFirstKeepsTheVariablesInOrder) {
  const auto read = with_ply_order(parse_laminate("[0/90/theta1/theta2]s"), PlyOrder::midplane_first);
  ASSERT_EQ(read.variables, (std::vector<std::string>{"theta1", "theta2"}));
  const double values[] = {-31.1, -7.59};
  const std::vector<double> written_out{-7.59, -31.1, 90, 0, 0, 90, -31.1, -7.59};
  EXPECT_EQ(read.ply_angles(values), written_out);
}

TEST(PlyOrder, MidplaneFirstNeedsASymmetricStack) {
  EXPECT_THROW(with_ply_order(parse_laminate("[0/90/theta]"), PlyOrder::midplane_first), InputError);
  EXPECT_THROW(ply_order_from("inner_first", "laminate.order"), InputError);
  EXPECT_EQ(ply_order_from("midplane_first", "laminate.order"), PlyOrder::midplane_first);
}

}  // namespace
}  // namespace propopt
