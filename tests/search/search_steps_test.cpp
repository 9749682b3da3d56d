// The pieces both engines share: the stopper, the discount, settling and the root.
#include <gtest/gtest.h>

#include <thread>

#include "staralgo/search/search_steps.h"
#include "staralgo/search/stopper.h"
#include "toy/toy_game.h"

namespace staralgo::search {
namespace {

TEST(TimeDiscount, TheOriginalsRate) {
  EXPECT_NEAR(time_discount(2880, 0.999), 0.75, 0.001);
  EXPECT_NEAR(time_discount(400, 0.999), 0.961, 0.001);
  EXPECT_EQ(time_discount(0, 0.999), 1.0);
  EXPECT_EQ(time_discount(-5, 0.999), 1.0);
  EXPECT_EQ(time_discount(1000, 1.0), 1.0);
}

TEST(Stopper, CapsAreSharedOrSplit) {
  Stopper s;
  s.start(SearchBudget::capped(10));
  // Split over 3 workers: 4 + 3 + 3, the first takes the remainder.
  EXPECT_EQ(s.share(0, 3), 4u);
  EXPECT_EQ(s.share(1, 3), 3u);
  EXPECT_EQ(s.share(2, 3), 3u);
  EXPECT_TRUE(Stopper::reached(4, 4));
  EXPECT_FALSE(Stopper::reached(3, 4));
  EXPECT_FALSE(Stopper::reached(1000, 0));  // no cap
  // Shared: exactly 10 claims succeed, then everyone is stopped.
  int granted = 0;
  while (s.claim()) ++granted;
  EXPECT_EQ(granted, 10);
  EXPECT_TRUE(s.stopped());
  EXPECT_TRUE(s.check(false));
  // Restarting clears the flag and the counter.
  s.start(SearchBudget::capped(2));
  EXPECT_FALSE(s.stopped());
  EXPECT_TRUE(s.claim());
  EXPECT_EQ(s.share(0, 1), 2u);
}

TEST(Stopper, WithoutADeadlinePollNeverStops) {
  Stopper s;
  s.start(SearchBudget{});
  for (int i = 0; i < 100000; ++i) ASSERT_FALSE(s.poll());
  s.stop();
  EXPECT_TRUE(s.poll());
}

TEST(Stopper, TheTimekeeperStopsSoonAfterTheDeadline) {
  Stopper s;
  const SearchBudget b = SearchBudget::micros(2000);
  s.start(b);
  std::uint64_t units = 0;
  // Units of ~1 us of work: poll must stop the loop, and not before the deadline.
  while (!s.poll()) {
    const std::int64_t until = now_ns() + 1000;
    while (now_ns() < until) {
    }
    ++units;
  }
  const std::int64_t now = now_ns();
  EXPECT_GE(now, b.deadline_ns);
  EXPECT_GT(units, 0u);
  EXPECT_TRUE(s.stopped());
  // Other workers see the flag; the timekeeper keeps saying stop.
  EXPECT_TRUE(s.check(false));
  EXPECT_TRUE(s.check(true));
}

TEST(Stopper, AStoppedSearchStopsEveryWorker) {
  Stopper s;
  s.start(SearchBudget{});
  std::atomic<int> done{0};
  std::thread t([&] {
    while (!s.check(false)) std::this_thread::yield();
    done = 1;
  });
  s.stop();
  t.join();
  EXPECT_EQ(done.load(), 1);
}

TEST(SearchSteps, SettleAndPrepareRootOnTheToyGame) {
  test::ToyGame game;
  test::ToyGame::State s;
  s.stones = 9;
  test::ToyGame::Moves moves;
  test::ToyGame::Move mv;
  bool forced = true;
  const Player p = prepare_root(game, s, moves, mv, 100000, forced);
  EXPECT_EQ(p, game.to_move(s));
  EXPECT_FALSE(forced);
  EXPECT_EQ(game.move_count(moves), 3u);
  // One stone left: the single choice is played by settle (and marked forced at a root).
  test::ToyGame::State one;
  one.stones = 1;
  test::ToyGame::State root = one;
  EXPECT_EQ(prepare_root(game, root, moves, mv, 100000, forced), Player::kMax);
  EXPECT_TRUE(forced);
  EXPECT_EQ(mv.take, 1);
  EXPECT_EQ(settle(game, one, moves, mv, 100000), Player::kNone);
  EXPECT_TRUE(game.terminal(one));
  // A terminal state is a leaf for both.
  test::ToyGame::State end = s;
  for (int guard = 0; guard < 1000 && !game.terminal(end); ++guard) {
    if (game.to_move(end) == Player::kNone) {
      game.advance(end, 100000);
      continue;
    }
    game.moves(end, game.to_move(end), moves);
    game.decode(moves, 0, mv);
    game.apply(end, moves, mv);
  }
  ASSERT_TRUE(game.terminal(end));
  EXPECT_EQ(settle(game, end, moves, mv, 100000), Player::kNone);
  EXPECT_EQ(prepare_root(game, end, moves, mv, 100000, forced), Player::kNone);
  EXPECT_NEAR(discounted_value(game, end, game.frame(end), 0.999), game.value(end), 1e-12);
}

}  // namespace
}  // namespace staralgo::search
