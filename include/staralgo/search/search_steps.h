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
