#include <gtest/gtest.h>

#include "model_fixture.h"
#include "staralgo/model/bias_policy.h"

namespace staralgo::model {
namespace {

using test::ModelFixture;

TEST(Actions, JointCountAndDecodeCoverEveryCombination) {
  ModelFixture f;
  GameState s = f.typical();
  ChoiceSet cs;
  collect_choices(*f.fm, s, Player::kMax, cs);
  ASSERT_GT(cs.n, 1);
  std::uint64_t expect = 1;
  for (int i = 0; i < cs.n; ++i) expect *= cs.choice[i].n;
  EXPECT_EQ(cs.joint_count(), expect);
  JointAction a, b;
  decode_joint(cs, 0, a);
  decode_joint(cs, expect - 1, b);
  for (int i = 0; i < cs.n; ++i) {
    EXPECT_EQ(a.pick[i], 0);
    EXPECT_EQ(b.pick[i], cs.choice[i].n - 1);
  }
  EXPECT_FALSE(a == b);
  EXPECT_NE(a.hash(), b.hash());
}

TEST(Actions, JointCountSaturates) {
  ChoiceSet cs;
  cs.n = 100;
  for (int i = 0; i < cs.n; ++i) cs.choice[i].n = 16;
  EXPECT_EQ(cs.joint_count(), UINT64_MAX);
}

TEST(Actions, BuildingsOnlyDoNothing) {
  ModelFixture f;
  GameState s = f.typical();
  Action acts[kMaxActionsPerGroup];
  for (int i = 0; i < s.size(); ++i)
    if (s.group(i).is_building()) {
      ASSERT_EQ(f.fm->legal_actions(s, i, acts), 1);
      EXPECT_EQ(acts[0].order, Order::kNothing);
    }
}

TEST(BiasPolicy, WeightsArePositiveAndSamplingIsSeeded) {
  ModelFixture f;
  GameState s = f.typical();
  ChoiceSet cs;
  collect_choices(*f.fm, s, Player::kMax, cs);
  BiasPolicy::Context ctx;
  BiasPolicy::make_context(*f.fm, s, Player::kMax, ctx);
  float w[kMaxActionsPerGroup];
  for (int i = 0; i < cs.n; ++i) {
    BiasPolicy::weights(ctx, cs.choice[i], w);
    float sum = 0;
    for (int k = 0; k < cs.choice[i].n; ++k) {
      EXPECT_GE(w[k], 0.0f);
      sum += w[k];
    }
    EXPECT_GT(sum, 0.0f);
  }
  Rng r1(5), r2(5);
  JointAction a, b;
  for (int k = 0; k < 20; ++k) {
    BiasPolicy::sample(ctx, cs, r1, a);
    BiasPolicy::sample(ctx, cs, r2, b);
    EXPECT_TRUE(a == b);
  }
  BiasPolicy::most_probable(ctx, cs, a);
  EXPECT_EQ(a.n, cs.n);
}

TEST(BiasPolicy, ActionTypesFollowTheFeatureBits) {
  ModelFixture f;
  GameState s;
  f.add(s, Player::kMax, "Terran_Command_Center", 1, 0);
  f.add(s, Player::kMax, "Terran_Marine", 4, 5);
  f.add(s, Player::kMax, "Terran_Marine", 4, 4);
  f.add(s, Player::kMin, "Zerg_Hatchery", 1, 15);
  f.add(s, Player::kMin, "Zerg_Zergling", 4, 6);
  BiasPolicy::Context ctx;
  BiasPolicy::make_context(*f.fm, s, Player::kMax, ctx);
  EXPECT_EQ(BiasPolicy::action_type(ctx, 1, {Order::kIdle, 5}), 0);
  // To region 4: a friend there, no enemy, towards own base (0), away from the enemy base.
  EXPECT_EQ(BiasPolicy::action_type(ctx, 1, {Order::kMove, 4}), 2 + 0b1010);
  // To region 6: an enemy there, towards the enemy base.
  EXPECT_EQ(BiasPolicy::action_type(ctx, 1, {Order::kMove, 6}), 2 + 0b0101);
}

}  // namespace
}  // namespace staralgo::model
