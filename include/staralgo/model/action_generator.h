// Action generation: the choices of one player (legal actions of each ready group) and joint
// actions over them (one action per ready group), enumerated in mixed radix, sampled uniformly,
// or sampled from the learned bias policy — always into caller-owned buffers, never allocating
// (Stockfish's movegen style).
#pragma once

#include <cstdint>

#include "staralgo/core/rng.h"
#include "staralgo/model/forward_model.h"

namespace staralgo::model {

class BiasPolicy;

/// The legal actions of one ready group.
struct GroupChoice {
  std::int16_t group = 0;
  std::uint8_t n = 0;
  Action actions[kMaxActionsPerGroup];
};

/// Everything one player may decide now. With ModelParams::move_together, groups that share a
/// leader's region and legal actions are followers: they take the leader's pick.
struct ChoiceSet {
  Player player = Player::kNone;
  int n = 0;
  GroupChoice choice[kMaxGroups];
  int n_followers = 0;
  std::int16_t follower[kMaxGroups];       ///< group index of each follower
  std::uint8_t follows[kMaxGroups];        ///< the choice (leader) it follows

  /// Number of joint actions, saturating at UINT64_MAX (the original's size_t overflowed).
  std::uint64_t joint_count() const noexcept;
};

/// One joint action: the index of the chosen action in each choice.
struct JointAction {
  int n = 0;
  std::uint8_t pick[kMaxGroups];
  friend bool operator==(const JointAction& a, const JointAction& b) noexcept {
    if (a.n != b.n) return false;
    for (int i = 0; i < a.n; ++i)
      if (a.pick[i] != b.pick[i]) return false;
    return true;
  }
  std::uint64_t hash() const noexcept;
};

/// Fills `out` with the ready groups of `p` and their legal actions.
void collect_choices(const ForwardModel& m, const GameState& s, Player p, ChoiceSet& out) noexcept;
/// The `index`-th joint action (first group fastest); index < joint_count().
void decode_joint(const ChoiceSet& c, std::uint64_t index, JointAction& out) noexcept;
/// Each group picks uniformly.
void sample_uniform(const ChoiceSet& c, Rng& rng, JointAction& out) noexcept;
/// Issues a joint action (apply() of the forward model).
void apply_joint(const ForwardModel& m, GameState& s, const ChoiceSet& c, const JointAction& j) noexcept;
/// Action `j` picks for choice `i`.
inline const Action& picked(const ChoiceSet& c, const JointAction& j, int i) noexcept {
  return c.choice[i].actions[j.pick[i]];
}

}  // namespace staralgo::model
