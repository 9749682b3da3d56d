// Combat models: predict and play out a fight between the groups of both players in one region.
//
// Three attrition models share one interface (docs/algorithms.md, "Combat models", with the
// original's bugs fixed):
//  * Sustained DPF  — each side keeps its starting damage rate for the whole fight.
//  * Decreased DPF  — units die one at a time; rates fall as units die; each attacking group
//                     focuses the first target it can hurt in the enemy's target order.
//  * Lanchester     — the square law with per-unit kill rates from the damage table.
// All use the DamageTable (armour, shields, upgrades, size ratios, overkill granularity).
//
// Target order — which enemy dies first — is a policy (TargetOrder): by threat (damage per frame
// the target deals divided by its pool, highest first: what focus-fire scripts such as SparCraft's
// NOKDPS do), by the original's learned priority tables (docs/algorithms.md), or by destroy
// score. Passive buildings always die last.
//
// Models are stateless and thread-safe; calls are noexcept and allocate nothing (fixed arrays).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string_view>

#include "staralgo/core/types.h"
#include "staralgo/model/damage_table.h"
#include "staralgo/model/game_state.h"

namespace staralgo::model {

enum class CombatModelKind : std::uint8_t { kSustained, kDecreased, kLanchester };
enum class TargetOrder : std::uint8_t { kThreat, kLearnedPriority, kDestroyScore };

const char* to_string(CombatModelKind k) noexcept;
/// The model named `name` ("sustained", "decreased", "lanchester"); InvalidArgument otherwise.
CombatModelKind parse_combat_model(std::string_view name);
const char* to_string(TargetOrder t) noexcept;

/// Knobs of the combat models.
struct CombatParams {
  TargetOrder target_order = TargetOrder::kThreat;
  /// Units with a shorter range than their enemies start firing after closing the gap at their
  /// top speed (Decreased DPF only): (enemy range - own range) / speed frames.
  bool model_range = true;
  /// Each group's first attack lands whole when it starts firing, then damage accrues at its
  /// rate (Decreased DPF only; false: the original's smooth rate from the start, so every kill
  /// came one cooldown late).
  bool first_volley = true;
  /// Short-range attackers walk to their next target after each kill (Decreased DPF only): a
  /// group whose weapon reaches at most `retarget_range_px` (melee units and Firebats) loses,
  /// per kill, (the victim's width / its speed) × the share of the group that stood around the
  /// victim, folded into its rate as a duty cycle (no memory between calls). 0 turns it off.
  /// Units with reach keep firing at the next unit in range.
  float retarget_range_px = 32.0f;
  /// Most attackers that stand around one victim. Fewer do when the victim dies in fewer
  /// attacks (no overkill: the rest strike another), so a group's share of the walk is
  /// min(1, min(ring, attacks to kill the victim) / count).
  float retarget_ring = 6.0f;
  /// Extra units hit by one splash attack per additional unit in the target group, times 0..1.
  /// 0 turns splash off (SparCraft's rules); Brood War's clumped armies sit near 0.25.
  float splash_weight = 0.0f;
  /// Stop simulating after this many frames (a stalemate guard).
  Frame max_frames = 24 * 60 * 10;
  /// Throws InvalidArgument naming the bad field.
  void validate() const;
};

/// One group's part in a fight. Hit points are in points (float) inside the models.
struct Combatant {
  std::int16_t group = -1;   ///< index in the GameState (-1 for free-standing fights)
  UnitTypeId type = 0;
  bool shoots = true;        ///< false for groups leaving the fight (they take damage only)
  bool passive = false;      ///< a building that cannot attack: dies last
  float count = 0;           ///< units alive (integral except inside Lanchester)
  float hp = 0;              ///< average pool per unit, points
  float front_damage = 0;    ///< damage already on the front unit (Decreased)
  float delay = 0;           ///< frames before it starts firing (range/approach)
  /// Its first attack of the fight is still to come: a unit in range fires at once, then every
  /// cooldown (Decreased DPF fires it as one volley when the group starts firing).
  bool volley = true;
  /// Each unit's attack consumes it (Scourge, Infested Terran; `UnitType::is_suicide`, filled
  /// by prepare): it strikes once, with as many units as its target needs, and is gone.
  bool suicide = false;
};

/// Both sides of one fight. Side index = index_of(Player).
struct CombatInput {
  /// The entries are left unwritten: only side[s][0..n[s]) is ever read, and each is written
  /// when added (add()), so a fight costs what it holds, not 6 KB of zeroing per input (the
  /// forward model builds one per advance).
  CombatInput() noexcept {}
  /// Copies only the entries in use.
  CombatInput(const CombatInput& o) noexcept { *this = o; }
  CombatInput& operator=(const CombatInput& o) noexcept {
    if (this == &o) return *this;
    n = o.n;
    table = o.table;
    for (int s = 0; s < 2; ++s)
      for (int k = 0; k < n[s]; ++k) side[s][k] = o.side[s][k];
    return *this;
  }
  union {
    std::array<std::array<Combatant, kMaxGroups>, 2> side;
  };
  std::array<int, 2> n{0, 0};
  const DamageTable* table = nullptr;

  /// Appends a default combatant to side `s` (the caller checks capacity) and returns it.
  Combatant& add(int s) noexcept { return side[s][n[s]++] = Combatant{}; }

  /// Units alive on a side.
  float alive(int s) const noexcept;
  /// True when some group of side `s` can still damage some living enemy.
  bool can_hurt(int s) const noexcept;
};

/// The result of playing a fight out.
struct CombatResult {
  float frames = 0;                  ///< how long it lasted (or the frames simulated)
  Player winner = Player::kNone;     ///< kNone: both dead, or neither can hurt the other (draw)
  bool finished = false;             ///< one side destroyed, or no side can hurt the other
};

class CombatModel {
 public:
  virtual ~CombatModel() = default;
  virtual CombatModelKind kind() const noexcept = 0;
  /// Plays the fight in place for up to `frames` frames (<= 0: to the end, bounded by
  /// params.max_frames). Counts and hit points of `in` are updated.
  virtual CombatResult simulate(CombatInput& in, float frames) const noexcept = 0;
  /// Frames until the fight is decided (infinity when no side can hurt the other). Default:
  /// simulate a copy to the end.
  virtual float predict_length(const CombatInput& in) const noexcept;

  const CombatParams& params() const noexcept { return params_; }

  /// Sorts each side of `in` into the order the enemy kills it (the target-order policy) and
  /// fills `passive`, `delay`. Called by the forward model before simulate/predict.
  void prepare(CombatInput& in) const noexcept;

  static std::unique_ptr<CombatModel> create(CombatModelKind kind, CombatParams params = {});

 protected:
  explicit CombatModel(CombatParams p) : params_(p) {}
  CombatParams params_;
};

}  // namespace staralgo::model
