// BiasPolicy: the Naive-Bayes "squad action" model learned from professional replays by Uriarte
// & Ontanon (AIIDE 2016), as shipped in the original (docs/algorithms.md, "The learned prior").
//
// Each action of a group maps to one of 18 types: Idle, Attack, or Move with four feature bits
// (to a region holding a friend, holding an enemy, towards the own base, towards the enemy
// base). Retreat is scored as the Move type of its destination. The score of a type t with the
// set S of types available is prior[t] * prod_{u in S} L[t][u] * prod_{u not in S, u != Idle}
// (1 - L[t][u]); an action's weight is its type's score divided by how many actions share the
// type. Features are computed once per state from region occupancy; tables are plain arrays.
// Stateless and thread-safe.
#pragma once

#include "staralgo/core/rng.h"
#include "staralgo/model/action_generator.h"

namespace staralgo::model {

class BiasPolicy {
 public:
  static constexpr int kTypes = 18;

  /// Per-state features shared by all groups of a player (computed in O(groups)).
  struct Context {
    Player player = Player::kNone;
    const ForwardModel* model = nullptr;
    const GameState* state = nullptr;
    std::uint64_t friend_regions[kMaxRegions / 64] = {};
    std::uint64_t enemy_regions[kMaxRegions / 64] = {};
    RegionId own_bases[8];
    int n_own_bases = 0;
    RegionId enemy_bases[8];
    int n_enemy_bases = 0;
  };

  static void make_context(const ForwardModel& m, const GameState& s, Player p, Context& ctx) noexcept;
  /// The action type (0..17) of action `a` of `group`.
  static int action_type(const Context& ctx, int group, const Action& a) noexcept;
  /// Weights (unnormalised, >= 0, sum > 0) of each action of a choice into `out`.
  static void weights(const Context& ctx, const GroupChoice& c, float* out) noexcept;
  /// Samples a joint action from the per-group distributions.
  static void sample(const Context& ctx, const ChoiceSet& c, Rng& rng, JointAction& out) noexcept;
  /// Each group's most probable action (first on ties).
  static void most_probable(const Context& ctx, const ChoiceSet& c, JointAction& out) noexcept;
};

}  // namespace staralgo::model
