// The fight memo (src/model/fight_memo.h) changes what a fight costs, never what it does: the
// same random playouts with the memo on and off must pass through equal states, also when the
// memo answers from fights it met in an earlier playout, and when several forward models with
// different rules share one thread's memo.
#include <gtest/gtest.h>

#include "model/fight_memo.h"
#include "model_fixture.h"
#include "staralgo/core/rng.h"

namespace staralgo::model {
namespace {

using test::ModelFixture;

ModelParams with_memo(bool on, ModelParams p = {}) {
  p.memo_fights = on;
  return p;
}

// Plays `seed`'s random playout from `start` on both models side by side; fails at the first
// state where they differ. Returns the number of advance calls.
int play_twins(const ModelFixture& with, const ModelFixture& without, const GameState& start, int seed) {
  Rng rng(static_cast<std::uint64_t>(seed));
  GameState a = start, b = start;
  ChoiceSet ca, cb;
  JointAction j;
  const Frame horizon = start.frame() + 2880;
  int advances = 0;
  for (int steps = 0; steps < 400; ++steps) {
    const Player p = with.fm->to_move(a);
    EXPECT_EQ(p, without.fm->to_move(b));
    if (p == Player::kNone) {
      if (with.fm->terminal(a) || a.frame() >= horizon) break;
      with.fm->advance(a, horizon);
      without.fm->advance(b, horizon);
      ++advances;
    } else {
      collect_choices(*with.fm, a, p, ca);
      collect_choices(*without.fm, b, p, cb);
      EXPECT_EQ(ca.n, cb.n);
      sample_uniform(ca, rng, j);
      apply_joint(*with.fm, a, ca, j);
      apply_joint(*without.fm, b, cb, j);
    }
    if (!(a == b)) {
      ADD_FAILURE() << "seed " << seed << ": states differ after step " << steps << " at frame " << a.frame();
      return advances;
    }
  }
  GameState sa = a, sb = b;  // a horizon's settled fights, too
  with.fm->settle_fights(sa);
  without.fm->settle_fights(sb);
  EXPECT_TRUE(sa == sb) << "seed " << seed << ": settled states differ";
  return advances;
}

TEST(FightMemo, PlayoutsPassThroughTheSameStatesWithAndWithoutIt) {
  const ModelFixture with(with_memo(true)), without(with_memo(false));
  const GameState start = with.typical();
  ASSERT_TRUE(start == without.typical());
  const detail::FightMemo& memo = detail::FightMemo::local();
  const std::uint64_t hits0 = memo.hits();
  int advances = 0;
  // Each seed twice: the second playout meets the fights of the first again, as a search's
  // iterations do below its root.
  for (int seed = 0; seed < 60; ++seed)
    for (int pass = 0; pass < 2; ++pass) advances += play_twins(with, without, start, seed);
  EXPECT_GT(advances, 1000);
  EXPECT_GT(memo.hits(), hits0 + 100) << "the second passes should have been answered from the memo";
}

TEST(FightMemo, ModelsWithOtherRulesNeverShareAnAnswer) {
  // Three rule sets on one thread, interleaved fight by fight: each model with the memo must
  // follow its own twin without it, although their fights are built alike.
  ModelParams no_volley;
  no_volley.combat_params.first_volley = false;
  ModelParams lanchester;
  lanchester.combat = CombatModelKind::kLanchester;
  ModelParams no_siege;
  no_siege.damage.tanks_fight_sieged = false;
  const ModelFixture plain(with_memo(true)), plain_off(with_memo(false));
  const ModelFixture a(with_memo(true, no_volley)), a_off(with_memo(false, no_volley));
  const ModelFixture b(with_memo(true, lanchester)), b_off(with_memo(false, lanchester));
  const ModelFixture c(with_memo(true, no_siege)), c_off(with_memo(false, no_siege));
  const GameState start = plain.typical();
  for (int seed = 100; seed < 130; ++seed) {
    play_twins(plain, plain_off, start, seed);
    play_twins(a, a_off, start, seed);
    play_twins(b, b_off, start, seed);
    play_twins(c, c_off, start, seed);
  }
}

TEST(FightMemo, TheApproachAlreadyServedIsPartOfTheFight) {
  // Zealots closing on Dragoons: two fights alike but for how long the Zealots have already
  // walked in. The memo must not answer the second with the first's outcome.
  const ModelFixture with(with_memo(true)), without(with_memo(false));
  for (int engaged : {0, 6, 12, 0}) {
    GameState s;
    s.set_frame(1000);
    with.add(s, Player::kMax, "Protoss_Zealot", 10, 5);
    with.add(s, Player::kMin, "Protoss_Dragoon", 6, 5);
    for (Group& g : s.groups()) {
      g.order = Order::kAttack;
      g.start = 1000;
      g.end = 1000 + 720;
      g.engaged = static_cast<std::uint8_t>(engaged);
    }
    GameState a = s, b = s;
    with.fm->advance(a, 1000 + 12);
    without.fm->advance(b, 1000 + 12);
    EXPECT_TRUE(a == b) << "served " << 2 * engaged << " frames";
    EXPECT_EQ(a.frame(), 1012);
  }
}

TEST(FightMemo, LargeFightsAreNotRemembered) {
  // More groups than an entry holds: key 0, played as without the memo.
  ModelFixture f;
  GameState s;
  s.set_frame(100);
  const char* types[] = {"Terran_Marine", "Terran_Firebat", "Terran_Medic", "Terran_Vulture", "Terran_Goliath", "Terran_Ghost", "Terran_Wraith"};
  for (const char* t : types) f.add(s, Player::kMax, t, 3, 5);
  const char* zerg[] = {"Zerg_Zergling", "Zerg_Hydralisk", "Zerg_Mutalisk", "Zerg_Ultralisk", "Zerg_Lurker", "Zerg_Scourge", "Zerg_Guardian"};
  for (const char* t : zerg) f.add(s, Player::kMin, t, 3, 5);
  CombatInput in;
  in.n = {0, 0};
  for (int i = 0; i < s.size(); ++i) {
    Combatant& c = in.add(index_of(s.group(i).player));
    c.group = static_cast<std::int16_t>(i);
    c.type = s.group(i).type;
    c.count = s.group(i).count;
    c.hp = 40;
  }
  ASSERT_GT(in.n[0] + in.n[1], detail::FightMemo::kMaxCombatants);
  EXPECT_EQ(detail::FightMemo::key(1, s, in, 24.0f), 0u);
  in.n = {3, 3};
  EXPECT_NE(detail::FightMemo::key(1, s, in, 24.0f), 0u);
  EXPECT_NE(detail::FightMemo::key(1, s, in, 24.0f), detail::FightMemo::key(2, s, in, 24.0f)) << "the model is part of the key";
  EXPECT_NE(detail::FightMemo::key(1, s, in, 24.0f), detail::FightMemo::key(1, s, in, 48.0f)) << "the step is part of the key";
}

}  // namespace
}  // namespace staralgo::model
