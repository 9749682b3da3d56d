// Steps both engines take the same way, written once: settling a state to its next real
// decision, preparing the root, and the time-discounted value of a leaf.
#pragma once

#include <cmath>

#include "staralgo/core/types.h"
#include "staralgo/search/game.h"

namespace staralgo::search {

/// The original's time discount: `per_10_frames` per 10 frames elapsed (0.999: 400 f -> 0.961,
/// 2,880 f -> 0.750); 1 for no time elapsed. Sooner gains are worth more.
inline double time_discount(Frame elapsed, double per_10_frames) noexcept {
  if (elapsed <= 0) return 1.0;
  return std::pow(per_10_frames, static_cast<double>(elapsed) / 10.0);
}

/// The game's value of `s` (kMax's view) discounted by the time since `root_frame`.
template <DurativeGame G>
double discounted_value(const G& game, const typename G::State& s, Frame root_frame, double per_10_frames) noexcept {
  return game.value(s) * time_discount(game.frame(s) - root_frame, per_10_frames);
}

/// A playout from `s`: the game's policy for both sides (its informed policy, through the
/// optional playout_step fast path when it has one; else uniform) until `limit` or the end of
/// the game. `stop()` is asked at every step, whichever branch it takes (a check placed after
/// apply() alone was once skipped for whole playouts); false when it said stop.
template <DurativeGame G, class Stop>
bool play_out(const G& game, typename G::State& s, typename G::Moves& moves, typename G::Move& mv, Rng& rng, Frame limit,
              bool informed, Stop&& stop) noexcept {
  for (int steps = 1; steps < 100000; ++steps) {
    if (stop()) return false;
    if (game.frame(s) >= limit) break;
    // A player to move means the game is not over (to_move answers kNone in a terminal state),
    // so terminal() — another scan — is asked only when nobody may move; and since advance()
    // leaves a terminal state as it is (the concept's promise), only when advance() moved no
    // time: a state it moved on from was not terminal.
    const Player p = game.to_move(s);
    if (p == Player::kNone) {
      const Frame before = game.frame(s);
      game.advance(s, limit);
      if (game.frame(s) == before && game.terminal(s)) break;
      continue;
    }
    if constexpr (HasPlayoutStep<G>) {
      if (informed) {
        game.playout_step(s, p, moves, rng);
        continue;
      }
    }
    game.moves(s, p, moves);
    if (informed) game.sample_policy(s, moves, rng, mv);
    else game.sample_uniform(moves, rng, mv);
    game.apply(s, moves, mv);
  }
  return true;
}

/// Advances `s` to its next real decision: time moves on while nobody may act, and a mover with
/// a single choice plays it at once. Returns the mover, or kNone at a leaf (terminal, or the
/// frame limit). `moves` then holds the mover's choices.
template <DurativeGame G>
Player settle(const G& game, typename G::State& s, typename G::Moves& moves, typename G::Move& mv, Frame limit) noexcept {
  for (int guard = 0; guard < 10000; ++guard) {
    if (game.terminal(s) || game.frame(s) >= limit) return Player::kNone;
    const Player p = game.to_move(s);
    if (p == Player::kNone) {
      game.advance(s, limit);
      continue;
    }
    game.moves(s, p, moves);
    if (game.move_count(moves) != 1) return p;
    game.decode(moves, 0, mv);
    game.apply(s, moves, mv);
  }
  return Player::kNone;
}

/// The root of a search: time is advanced to the first decision when nobody may act yet; the
/// mover's choices go to `moves`. When the mover has at most one choice it is decoded into `mv`
/// and `forced` is set (nothing to search). Returns the mover (kNone: a terminal root).
template <DurativeGame G>
Player prepare_root(const G& game, typename G::State& s, typename G::Moves& moves, typename G::Move& mv, Frame limit,
                    bool& forced) noexcept {
  forced = false;
  if (!game.terminal(s) && game.to_move(s) == Player::kNone) game.advance(s, limit);
  const Player p = game.terminal(s) ? Player::kNone : game.to_move(s);
  if (p == Player::kNone) return p;
  game.moves(s, p, moves);
  if (game.move_count(moves) <= 1) {
    game.decode(moves, 0, mv);
    forced = true;
  }
  return p;
}

}  // namespace staralgo::search
