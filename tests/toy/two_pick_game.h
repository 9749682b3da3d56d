// Two-pick games: two decisions at frame 0, then the game ends with a value read from a table —
// the smallest games on which a search's statistics can be checked against a known answer.
//
// The first pick is kMax's, among `options[0]`; the second is `second`'s (kMax again: two squads
// of one side deciding together; kMin: the opponent's answer), among `options[1]`. The value
// (kMax's view) of picks (a, b), 1-based, is value[a - 1][b - 1], shown at `end_frame` (1 unless
// set). The most probable pick is 1.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "staralgo/core/rng.h"
#include "staralgo/core/types.h"

namespace staralgo::test {

struct TwoPickState {
  int picked = 0;
  int pick[2] = {0, 0};
  Frame frame = 0;
};
struct TwoPickMoves {
  int n = 1;
};
struct TwoPickMove {
  std::uint8_t pick = 1;
};

struct TwoPickRules {
  static constexpr int kMaxOptions = 8;
  int options[2] = {1, 1};
  Player second = Player::kMax;
  double value[kMaxOptions][kMaxOptions] = {};
  /// The frame the game ends and its value shows (0 before): time passes up to it after the
  /// picks, as far as each advance() is allowed.
  Frame end_frame = 1;
};

class TwoPickGame {
 public:
  using State = TwoPickState;
  using Moves = TwoPickMoves;
  using Move = TwoPickMove;

  explicit TwoPickGame(const TwoPickRules& rules) : rules_(rules) {}

  Player to_move(const State& s) const noexcept {
    return s.picked == 0 ? Player::kMax : s.picked == 1 ? rules_.second : Player::kNone;
  }
  bool terminal(const State& s) const noexcept { return s.picked >= 2 && s.frame >= rules_.end_frame; }
  Frame frame(const State& s) const noexcept { return s.frame; }
  void advance(State& s, Frame limit) const noexcept {
    if (s.picked >= 2) s.frame = std::min(rules_.end_frame, std::max(limit, s.frame + 1));
  }
  void moves(const State& s, Player, Moves& out) const noexcept { out.n = rules_.options[s.picked < 2 ? s.picked : 1]; }
  std::uint64_t move_count(const Moves& m) const noexcept { return static_cast<std::uint64_t>(m.n); }
  void decode(const Moves&, std::uint64_t i, Move& out) const noexcept { out.pick = static_cast<std::uint8_t>(i + 1); }
  void sample_uniform(const Moves& m, Rng& rng, Move& out) const noexcept {
    out.pick = static_cast<std::uint8_t>(1 + rng.below(static_cast<std::uint64_t>(m.n)));
  }
  void sample_policy(const State&, const Moves& m, Rng& rng, Move& out) const noexcept { sample_uniform(m, rng, out); }
  void most_probable(const State&, const Moves&, Move& out) const noexcept { out.pick = 1; }
  void apply(State& s, const Moves&, const Move& m) const noexcept { s.pick[s.picked++] = m.pick; }
  double value(const State& s) const noexcept {
    return s.picked < 2 || s.frame < rules_.end_frame ? 0.0 : rules_.value[s.pick[0] - 1][s.pick[1] - 1];
  }
  std::uint64_t move_hash(const Move& m) const noexcept { return 0x9E37u + m.pick; }
  std::size_t state_bytes(const State&) const noexcept { return sizeof(State); }
  void store_state(const State& s, void* out) const noexcept { std::memcpy(out, &s, sizeof s); }
  void load_state(const void* in, State& s) const noexcept { std::memcpy(&s, in, sizeof s); }
  std::size_t move_bytes(const Move&) const noexcept { return sizeof(Move); }
  void store_move(const Move& m, void* out) const noexcept { std::memcpy(out, &m, sizeof m); }
  void load_move(const void* in, Move& m) const noexcept { std::memcpy(&m, in, sizeof m); }
  std::uint64_t state_key(const State& s) const noexcept { return state_hash(s); }
  std::uint64_t state_hash(const State& s) const noexcept {
    return static_cast<std::uint64_t>(s.picked) * 131 + static_cast<std::uint64_t>(s.pick[0]) * 17 + static_cast<std::uint64_t>(s.pick[1]);
  }

 private:
  TwoPickRules rules_;
};

// The opponent's trap: kMax picks 1 or 2, kMin answers among six. Pick 1 is refuted by answer 1
// (-1) and wins against the other five (+1); pick 2 is worth 0.2 whatever the answer. A search
// that lets kMin answer sees pick 2 as the better (0.2 against -1).
inline TwoPickRules trap_rules() {
  TwoPickRules r;
  r.options[0] = 2;
  r.options[1] = 6;
  r.second = Player::kMin;
  for (int b = 0; b < 6; ++b) {
    r.value[0][b] = b == 0 ? -1.0 : 1.0;
    r.value[1][b] = 0.2;
  }
  return r;
}

// The trap with an opponent whose policy always answers 3 (one of the five replies that lose to
// pick 1): a habit, not a best answer.
class HabitTwoPickGame : public TwoPickGame {
 public:
  using TwoPickGame::TwoPickGame;
  void sample_policy(const State& s, const Moves& m, Rng& rng, Move& out) const noexcept {
    if (s.picked == 1) out.pick = 3;
    else sample_uniform(m, rng, out);
  }
};

}  // namespace staralgo::test
