// Squad scripts: a portfolio of hand-written behaviours that a squad can follow, used as the
// actions of the portfolio search (portfolio_game.h) and as the opponent model of its playouts.
//
// A squad, here, is what decides together at one decision point: the ready groups of one player
// in one region with one movement class (ground or air), whatever their unit types. A script
// turns the situation into an option: a goal region and whether to fight (Attack in contact) or
// avoid fighting (Retreat in contact). Each member then takes the concrete action that serves
// the option: in contact Attack or Retreat; out of contact Idle at the goal, else the legal move
// to the neighbour nearest the goal by its own movement class.
//
// The scripts (docs/algorithms.md says where each comes from):
//   hold      stay; fight back in contact.
//   advance   go to the nearest region holding enemies the squad can hurt (attack-nearest).
//   fall-back go to the nearest region with own buildings and no enemies; retreat in contact.
//   gather    join the own region holding the largest mobile army; once 70 % of the army is
//             there, strike the nearest enemy region it beats clearly (as raid).
//   raid      go to the nearest enemy region the squad (with the friends there) beats clearly.
//   defend    go to the nearest own base region that enemies are in.
//   engage    advance if the squad (with the friends there) wins the fight it heads for, else
//             fall back (the simulate-then-retreat rule, with a Lanchester estimate).
//   weakest   go to the reachable enemy region the squad beats by the widest margin (at least
//             raid's); off unless enabled (kDefaultScripts leaves it out).
// Options that give every member the same actions are merged (a squad in contact has at most
// two: fight or leave); the option keeps the set of scripts it stands for.
//
// Immutable, thread-safe, allocation-free: one instance serves every search thread.
#pragma once

#include <cstdint>

#include "staralgo/model/forward_model.h"

namespace staralgo::model {

enum class Script : std::uint8_t { kNone = 0, kHold, kAdvance, kFallBack, kGather, kRaid, kDefend, kEngage, kWeakest };
inline constexpr int kScriptCount = 9;  ///< including kNone
/// A set of scripts: bit s stands for script s.
using ScriptMask = std::uint16_t;
const char* to_string(Script s) noexcept;
/// Parses a script name (as to_string gives it); kNone when unknown.
Script script_from_string(const char* name) noexcept;
/// Every script but kNone.
inline constexpr ScriptMask kAllScripts = 0x1FE;
/// The scripts offered unless a caller chooses: all but weakest (measured, not kept;
/// docs/results.md).
inline constexpr ScriptMask kDefaultScripts = 0xFE;

/// The ready groups of one player in one region and movement class.
struct Squad {
  Player player = Player::kNone;
  RegionId region = kNoRegion;
  bool flyer = false;
  int n = 0;
  std::int16_t members[kMaxGroups];
};

/// What a script asks of a squad.
struct ScriptOption {
  Script script = Script::kHold;  ///< the first script (in enum order) that gives this option
  bool fight = true;              ///< in contact: Attack (true) or Retreat (false)
  RegionId goal = kNoRegion;
  ScriptMask scripts = 0;         ///< bit s set: script s gives this option
  friend bool operator==(const ScriptOption&, const ScriptOption&) = default;
};

struct ScriptParams {
  ScriptMask enabled = kDefaultScripts;  ///< bit s: script s is offered (hold always is)
  /// raid and weakest: the squad's Lanchester strength must exceed the defenders' by this factor.
  double raid_margin = 1.5;
  /// engage: attack when the strength ratio is at least this.
  double engage_margin = 1.0;
  /// What options() merges. kActions: scripts whose members' actions coincide now share one
  /// option. kGoals: only scripts with the same goal and fight share one. kNone: each script
  /// with a goal is an option of its own. Merged by actions, two scripts that take the same
  /// first step (advance and raid towards one neighbour) are one move, and the squad follows
  /// the first of them afterwards; less merged, the search tells their continuations apart, at
  /// the price of more children per node.
  enum class Merge : std::uint8_t { kActions, kGoals, kNone };
  Merge merge = Merge::kActions;
  void validate() const;
};

class ScriptPortfolio {
 public:
  /// The model must outlive the portfolio.
  explicit ScriptPortfolio(const ForwardModel& model, ScriptParams params = {});

  const ForwardModel& model() const noexcept { return *model_; }
  const ScriptParams& params() const noexcept { return params_; }

  /// How many squads of `p` are ready (distinct region and movement class among its ready groups).
  static int ready_squads(const GameState& s, Player p) noexcept;
  /// The ready squad of `p` holding the most hit points (n == 0 when p has no ready group).
  void next_squad(const GameState& s, Player p, Squad& out) const noexcept;
  /// The distinct options of squad `q`, hold first; fills `actions[o * q.n + m]` with member
  /// m's concrete action under option o. Returns the count (>= 1; 0 only for an empty squad).
  int options(const GameState& s, const Squad& q, ScriptOption* out, Action* actions) const noexcept;

  /// The option of one script for squad `q` (what options() would merge it into), with the
  /// members' actions in `actions[0..q.n)`; false when the script has no goal here (e.g. raid
  /// with nothing to raid) or is not enabled.
  bool option_for(const GameState& s, const Squad& q, Script script, ScriptOption& out, Action* actions) const noexcept;

  /// The concrete action group `g` takes under an option (fight, goal): what options() picks
  /// from its legal actions (in contact Attack or Retreat, else Idle at the goal or the move
  /// nearest it), computed directly.
  Action member_action(const GameState& s, int g, bool fight, RegionId goal) const noexcept;

  /// Where a group moving to `first` (a neighbour, on its way to `goal`) stops if it walks on
  /// while the way is clear: from `first`, on to the neighbour nearest the goal as member_action
  /// picks, while the region reached holds no group of the other player and is not the goal;
  /// at most kMaxLongMoveHops regions. `first` when it is the goal or holds enemies.
  RegionId long_move(const GameState& s, int g, RegionId first, RegionId goal) const noexcept;
  static constexpr int kMaxLongMoveHops = 8;

  /// Lanchester-square strength ratio of `ours` against `theirs` (> 1: ours should win); the
  /// groups are given by index. +inf when theirs cannot fight back, 0 when ours cannot hurt.
  double strength_ratio(const GameState& s, const std::int16_t* ours, int n_ours, const std::int16_t* theirs,
                        int n_theirs) const noexcept;

 private:
  struct Situation;
  struct MemberFacts;
  Action member_action(const GameState& s, int g, bool fight, RegionId goal, MemberFacts& facts) const noexcept;
  void contact_from(const GameState& s, const Situation& sit, int g, MemberFacts& facts) const noexcept;
  void situation(const GameState& s, Player p, Situation& out) const noexcept;
  /// The neighbour of `from` (by movement class, within legal_actions' cap) nearest `goal`, or
  /// kNoRegion when none is nearer than `from`.
  RegionId step_towards(bool flyer, RegionId from, RegionId goal) const noexcept;
  RegionId goal_of(Script sc, const GameState& s, const Squad& q, const Situation& sit, bool& fight) const noexcept;
  /// strength_ratio of squad q (with the own groups standing there) against the enemies of the
  /// situation's region entry k; +inf when there are none.
  double ratio_at(const GameState& s, const Squad& q, const Situation& sit, int k) const noexcept;

  const ForwardModel* model_;
  ScriptParams params_;
};

}  // namespace staralgo::model
