// A toy durative game with a known value, for testing the searches without StarCraft.
//
// "Durative Nim": a pile of stones; a player takes 1, 2 or 3 and is then busy for as many frames
// as stones taken. Whoever takes the last stone wins (+1 for kMax, -1 for kMin); a game still
// running at the horizon is worth 0. When both players are ready at once, the first mover
// alternates along the path (kMax first at the root), exactly like the StarCraft model.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "staralgo/core/rng.h"
#include "staralgo/core/types.h"

namespace staralgo::test {

struct ToyState {
  int stones = 0;
  Frame frame = 0;
  Frame ready[2] = {0, 0};
  Player first = Player::kMax;
  Player last_taker = Player::kNone;
};

struct ToyMoves {
  Player player = Player::kNone;
  int options = 0;  // take 1..options
};

struct ToyMove {
  std::uint8_t take = 1;
};

class ToyGame {
 public:
  using State = ToyState;
  using Moves = ToyMoves;
  using Move = ToyMove;

  Player to_move(const State& s) const noexcept {
    if (terminal(s)) return Player::kNone;
    const bool a = s.ready[0] <= s.frame, b = s.ready[1] <= s.frame;
    if (a && b) return s.first;
    return a ? Player::kMax : (b ? Player::kMin : Player::kNone);
  }
  bool terminal(const State& s) const noexcept { return s.stones <= 0; }
  Frame frame(const State& s) const noexcept { return s.frame; }
  void advance(State& s, Frame limit) const noexcept {
    if (terminal(s) || to_move(s) != Player::kNone) return;
    s.frame = std::min(limit, std::min(s.ready[0], s.ready[1]));
  }
  void moves(const State& s, Player p, Moves& out) const noexcept {
    out.player = p;
    out.options = std::min(3, s.stones);
  }
  std::uint64_t move_count(const Moves& m) const noexcept { return static_cast<std::uint64_t>(m.options); }
  void decode(const Moves&, std::uint64_t i, Move& out) const noexcept { out.take = static_cast<std::uint8_t>(i + 1); }
  void sample_uniform(const Moves& m, Rng& rng, Move& out) const noexcept { out.take = static_cast<std::uint8_t>(1 + rng.below(m.options)); }
  void sample_policy(const State&, const Moves& m, Rng& rng, Move& out) const noexcept { sample_uniform(m, rng, out); }
  void most_probable(const State&, const Moves&, Move& out) const noexcept { out.take = 1; }
  void apply(State& s, const Moves& m, const Move& mv) const noexcept {
    const int i = index_of(m.player);
    const bool both = s.ready[0] <= s.frame && s.ready[1] <= s.frame;
    s.stones -= mv.take;
    s.last_taker = m.player;
    s.ready[i] = s.frame + mv.take;
    if (both) s.first = opponent(s.first);
  }
  double value(const State& s) const noexcept {
    if (!terminal(s)) return 0.0;
    return s.last_taker == Player::kMax ? 1.0 : -1.0;
  }
  std::uint64_t move_hash(const Move& m) const noexcept { return 0x1234567ull * (m.take + 1); }
  std::size_t state_bytes(const State&) const noexcept { return sizeof(State); }
  void store_state(const State& s, void* out) const noexcept { std::memcpy(out, &s, sizeof(State)); }
  void load_state(const void* in, State& s) const noexcept { std::memcpy(&s, in, sizeof(State)); }
  std::size_t move_bytes(const Move&) const noexcept { return 1; }
  void store_move(const Move& m, void* out) const noexcept { *static_cast<std::uint8_t*>(out) = m.take; }
  void load_move(const void* in, Move& m) const noexcept { m.take = *static_cast<const std::uint8_t*>(in); }
  std::uint64_t state_hash(const State& s) const noexcept {
    std::uint64_t h = static_cast<std::uint64_t>(s.stones) * 0x9E3779B97F4A7C15ull;
    h ^= (static_cast<std::uint64_t>(s.frame) << 20) ^ (static_cast<std::uint64_t>(s.ready[0]) << 36) ^
         (static_cast<std::uint64_t>(s.ready[1]) << 48) ^ (static_cast<std::uint64_t>(s.first) << 8) ^
         static_cast<std::uint64_t>(s.last_taker);
    return h * 0xff51afd7ed558ccdull ^ (h >> 29);
  }
  std::uint64_t state_key(const State& s) const noexcept {
    return static_cast<std::uint64_t>(s.stones) * 1000003u + static_cast<std::uint64_t>(s.ready[0] - s.frame) * 101 +
           static_cast<std::uint64_t>(s.ready[1] - s.frame);
  }
};

/// Exact minimax value (for kMax) of a toy state, and the set of optimal first moves.
inline double toy_minimax(const ToyGame& g, ToyState s, Frame limit) {
  while (!g.terminal(s) && g.to_move(s) == Player::kNone && s.frame < limit) g.advance(s, limit);
  if (g.terminal(s) || s.frame >= limit) return g.value(s);
  const Player p = g.to_move(s);
  ToyMoves m;
  g.moves(s, p, m);
  double best = p == Player::kMax ? -2 : 2;
  for (int k = 0; k < m.options; ++k) {
    ToyState c = s;
    ToyMove mv;
    g.decode(m, static_cast<std::uint64_t>(k), mv);
    g.apply(c, m, mv);
    const double v = toy_minimax(g, c, limit);
    best = p == Player::kMax ? std::max(best, v) : std::min(best, v);
  }
  return best;
}

}  // namespace staralgo::test
