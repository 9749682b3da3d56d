// ForwardModel: the rules of the abstract game "considering durations" — which actions a group
// may take, what issuing them does, and how time advances to the next decision point while
// fights play out.
//
// Rules (docs/model.md; the original's defects and our fixes in docs/algorithms.md):
//  * A group is ready when its end frame <= now. Move/Retreat end on arrival (distance / top
//    speed; ground path, or straight line for flyers); Idle after `idle_frames`; Attack when the
//    combat model predicts the fight decided (at most `max_attack_frames`); buildings never.
//  * Contact => combat: wherever both players have groups present and one can hurt the other,
//    the fight progresses with every time step, whatever the orders. A group that leaves
//    (Move/Retreat) stays exposed — takes damage, does not shoot — for `disengage_frames`.
//  * In contact a group chooses Attack (if it can hurt an enemy there) or Retreat (to the
//    nearest region held by its side, buildings first); otherwise Idle or Move to a neighbour.
//  * Who moves: the player with ready groups; when both have, `state.first_mover()`, which
//    flips at every such simultaneous point (alternation along a path). The second player then
//    answers at the same frame. `normalize_root` makes the searching player (kMax) move first
//    and clamps every end frame to >= now: the original's enemy-rooted, time-reversed root
//    cannot happen here.
//
// Immutable after construction; every method is const, noexcept and allocation-free, so one
// instance serves all search threads (what the combat model answered for a fight is remembered
// per thread, outside the instance: src/model/fight_memo.h).
#pragma once

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "staralgo/model/combat_model.h"
#include "staralgo/model/damage_table.h"
#include "staralgo/model/game_state.h"
#include "staralgo/model/region_graph.h"
#include "staralgo/model/unit_catalog.h"

namespace staralgo::model {

inline constexpr int kMaxActionsPerGroup = 16;

/// Rules parameters, with units in the names.
struct ModelParams {
  Frame idle_frames = 400;          ///< how long an Idle order lasts
  Frame disengage_frames = 48;      ///< a leaving group is exposed this long (2 s)
  Frame max_attack_frames = 720;    ///< an Attack is reconsidered at least every 30 s
  bool allow_retreat = true;        ///< offer Retreat in contact (false: the original's forced Attack)
  /// Ready groups of one player in one region whose legal actions are identical decide as one:
  /// the first is the leader, the others follow its pick. Keeps armies together (a squad of
  /// marines and medics moves as one) and shrinks the joint action space. false: the
  /// original's one decision per group.
  bool move_together = true;
  /// Groups of one player sent from one region to the same region in one apply() travel as a
  /// convoy, at the pace of the slowest (as a bot moves a squad): they arrive together instead
  /// of in waves. false: each group at its own top speed.
  bool convoy = true;
  CombatModelKind combat = CombatModelKind::kDecreased;
  CombatParams combat_params;
  /// The planner assumes its tanks (and the enemy's) siege when they fight: on here, off in a
  /// free-standing fight (FightOptions), where a unit fights as named.
  DamageOptions damage{.tanks_fight_sieged = true};
  /// Remember, per thread, what the combat model answered for fights already played or
  /// predicted, and reuse it when the same fight comes again (src/model/fight_memo.h): the
  /// same states and values, fewer fight simulations. false: simulate every fight (the
  /// baseline the memo is tested and measured against).
  bool memo_fights = true;
  /// A group that leaves a region stays exposed there for `disengage_frames`; the end of that
  /// window is a step boundary of advance() only where the other side has a group in that
  /// region. Where it has none, the window's end changes nothing (no one can shoot the group or
  /// be shot by it there), so no step stops at it — about a third of a playout's steps. If an
  /// enemy arrives during the window, the steps after its arrival stop at the window's end
  /// again. The fights elsewhere are then advanced in fewer, longer steps (the same fight up to
  /// the rounding of counts between steps). false: every window's end is a step (the baseline
  /// it is measured against).
  bool skip_quiet_exits = true;
  /// Throws InvalidArgument naming the bad field.
  void validate() const;
};

/// Units that keep arriving: `count` units of `type` appear in `region` at frames start,
/// start + every, ... while `player` still owns a building (a bot's production, or an estimate
/// of the enemy's). Absolute frames, so one schedule serves every search of a game.
struct Reinforcement {
  Player player = Player::kMax;
  UnitTypeId type = 0;
  std::uint16_t count = 1;
  RegionId region = 0;
  Frame start = 0;
  Frame every = 0;
  friend bool operator==(const Reinforcement&, const Reinforcement&) = default;
};
inline constexpr int kMaxReinforcements = 64;

/// One group's new order inside a joint action.
struct GroupAction {
  std::int16_t group = 0;
  Action action;
};

class ForwardModel {
 public:
  /// The catalog and graph must outlive the model. Throws InvalidArgument on bad parameters.
  ForwardModel(const UnitCatalog& catalog, const RegionGraph& graph,
               const std::array<Upgrades, 2>& upgrades = {}, ModelParams params = {},
               std::vector<Reinforcement> production = {});
  ~ForwardModel();
  /// The same rules with another production schedule. The damage table and the fight memo's
  /// entries carry over, since neither depends on production: a bot whose production changes
  /// (a unit done, a queue started) gets its new model in microseconds instead of rebuilding
  /// the table. Throws InvalidArgument on a bad schedule, as the constructor.
  std::unique_ptr<ForwardModel> with_production(std::vector<Reinforcement> production) const;
  ForwardModel(const ForwardModel&) = delete;
  ForwardModel& operator=(const ForwardModel&) = delete;

  const UnitCatalog& catalog() const noexcept { return *catalog_; }
  const RegionGraph& graph() const noexcept { return *graph_; }
  const DamageTable& damage() const noexcept { return damage_; }
  const CombatModel& combat() const noexcept { return *combat_; }
  const ModelParams& params() const noexcept { return params_; }
  const std::vector<Reinforcement>& production() const noexcept { return production_; }

  /// A fresh group of `count` units of `type` at full health, idle and ready now.
  Group make_group(Player p, UnitTypeId type, int count, RegionId region, Frame now = 0) const noexcept;

  /// True when a side has no groups left, or neither side has anything but buildings.
  bool terminal(const GameState& s) const noexcept;
  /// The player who decides now, or kNone when no group is ready (call advance()).
  Player to_move(const GameState& s) const noexcept;
  /// What group `g` faces in its region: the test legal_actions() starts from.
  struct Contact {
    bool enemy_here = false;  ///< an exposed enemy group is there
    bool can_hit = false;     ///< g can hurt one of them
    bool threatened = false;  ///< one of them that is not leaving can hurt g
    /// In contact: the group must fight (Attack) or leave (Retreat).
    bool fighting() const noexcept { return enemy_here && (can_hit || threatened); }
  };
  Contact contact(const GameState& s, int g) const noexcept;
  /// contact() when the other player's groups in g's region are known: `enemies` lists them
  /// (any order; groups of g's player or elsewhere must not be in it), so no scan of the state.
  Contact contact_among(const GameState& s, int g, const std::uint8_t* enemies, int n) const noexcept;
  /// Legal actions of group `g` (ready or not) into `out` (kMaxActionsPerGroup); returns count >= 1.
  int legal_actions(const GameState& s, int g, Action* out) const noexcept;
  /// Issues new orders to some of `p`'s ready groups and sets the end frames (Attack lengths from
  /// the combat model). At a simultaneous point it flips the first mover.
  void apply(GameState& s, Player p, std::span<const GroupAction> actions) const noexcept;
  /// Advances time, playing out fights, until some group is ready, the game ends, or `limit`.
  void advance(GameState& s, Frame limit = kFrameNever) const noexcept;
  /// Prepares an observed state for a search by `kMax` (see the class comment).
  void normalize_root(GameState& s) const noexcept;

  /// Frames group `g` needs to reach `to` (kFrameNever when unreachable or immobile).
  Frame travel_frames(const Group& g, RegionId to) const noexcept;
  /// Where group `g` would retreat to, or kNoRegion.
  RegionId retreat_target(const GameState& s, int g) const noexcept;
  /// True when both players are present in `r` and one can hurt the other.
  bool in_contact(const GameState& s, RegionId r) const noexcept;
  /// Plays every fight under way in which no group is leaving to its end, at the current frame
  /// (served approach delays kept): what a state is worth once its fights are decided, so that
  /// an evaluation at a search horizon does not cut a fight in half. Fights with a leaving group
  /// are left as they are (the leaver would escape, or not, after `disengage_frames`).
  void settle_fights(GameState& s) const noexcept;
  /// Plays out one region's fight for `frames` (<= 0: to the end). Used by tools and tests.
  CombatResult resolve_combat(GameState& s, RegionId r, float frames) const noexcept;

 private:
  struct SameRules {};
  ForwardModel(SameRules, const ForwardModel& rules, std::vector<Reinforcement> production);
  void validate_production() const;
  bool exposed(const Group& g, Frame now) const noexcept;
  void note_enemy(const Group& g, const Group& e, Frame now, Contact& c) const noexcept;
  bool can_hurt(Player attacker_owner, UnitTypeId attacker, UnitTypeId target) const noexcept {
    return damage_.dpf(attacker_owner, attacker, target) > 0;
  }
  int build_input(const GameState& s, RegionId r, CombatInput& in) const noexcept;
  /// build_input() and in_contact() over one region's groups given by index (ascending);
  /// in_contact_among is the contact rule itself (in_contact lists the region's groups first).
  int build_input_among(const GameState& s, const std::uint8_t* idx, int n, CombatInput& in) const noexcept;
  bool in_contact_among(const GameState& s, const std::uint8_t* idx, int n) const noexcept;
  void add_combatant(const GameState& s, int g, CombatInput& in) const noexcept;
  /// Writes fight `in`'s survivors into `s`; true when a group was wiped out (count 0).
  bool write_back(GameState& s, const CombatInput& in) const noexcept;
  /// After prepare(): delays shortened by the time each group has already fought.
  static void served_delays(const GameState& s, CombatInput& in) noexcept;
  void schedule_attacks(GameState& s, RegionId r) const noexcept;
  /// Prepares fight `in` (built from `s`, in build order) and plays it for `frames` (<= 0: to
  /// its end) into `s`, or writes back the memo's outcome of the same fight. True when a group
  /// was wiped out (remove_dead has work to do).
  bool play_fight(GameState& s, CombatInput& in, float frames) const noexcept;
  /// The frames until fight `in` (built from `s`) is decided, from the memo or the combat model.
  float fight_length(const GameState& s, CombatInput& in) const noexcept;
  void remove_dead(GameState& s) const noexcept;
  /// The first production frame after `now` (kFrameNever when none).
  Frame next_spawn(Frame now) const noexcept;
  /// Adds the units due at frame `f`; true when any appeared.
  bool spawn(GameState& s, Frame f) const noexcept;

  const UnitCatalog* catalog_;
  const RegionGraph* graph_;
  ModelParams params_;
  DamageTable damage_;
  std::unique_ptr<CombatModel> combat_;
  std::vector<Reinforcement> production_;
  std::uint64_t memo_id_ = 0;  ///< this model's key in the fight memo (0: memo off)
};

}  // namespace staralgo::model
