// Identifiability: when two fitted settings move the fit targets in the same proportion (the chord
// and a second setting that only rescales the load), the targets cannot separate them; an effect
// that depends on the difference is then not determined by the targets.
#include <gtest/gtest.h>

#include <cmath>

#include "propopt/studies/paper/identifiability.hpp"

namespace propopt {
namespace {

TEST(Identifiability, AnEffectAlongTheUnseenDirectionIsNotDetermined) {
  IdentifiabilityInput in;
  in.parameters = {"chord_scale", "load_scale"};
  // Four targets that see only chord + load (columns equal up to 1e-6).
  in.residual_jacobian = {{1.0, 1.0}, {0.5, 0.5 + 1e-6}, {0.8, 0.8}, {0.3, 0.3}};
  in.effects = {"twist effect", "level"};
  in.effect_jacobian = {{3.0, -3.0}, {1.0, 1.0}};  // the effect depends on chord - load
  const auto r = analyse_identifiability(in);
  ASSERT_EQ(r.singular_values.size(), 2u);
  EXPECT_LT(r.singular_values[1], 1e-5);
  EXPECT_NEAR(std::abs(r.weakest_direction[0]), std::sqrt(0.5), 1e-4);
  EXPECT_GT(r.effect_per_residual[0], 1e5);  // not determined
  EXPECT_LT(r.effect_per_residual[1], 1e-3 * r.effect_per_residual[0]);  // determined
  EXPECT_EQ(r.dominant_parameter[1], 0);
}

TEST(Identifiability, FewerTargetsThanSettingsLeaveADirectionFree) {
  IdentifiabilityInput in{{"a", "b"}, {{1.0, 2.0}}, {"e"}, {{2.0, -1.0}}};
  const auto r = analyse_identifiability(in);
  EXPECT_EQ(r.singular_values.back(), 0.0);
  EXPECT_TRUE(std::isinf(r.effect_per_residual[0]));
}

}  // namespace
}  // namespace propopt
