// Helpers shared by the three combat models (internal).
#pragma once

#include <algorithm>

#include "staralgo/model/combat_model.h"

namespace staralgo::model::detail {

inline float dpf_of(const CombatInput& in, int s, const Combatant& a, const Combatant& t) noexcept {
  return in.table->dpf(static_cast<Player>(s), a.type, t.type);
}

/// Effective rate of one unit of `a` (side s) against every living target of the other side it
/// can hurt, restricted to flyers (air=1), ground (air=0) or all (air=-1): the pool-weighted
/// harmonic mean, i.e. pool / (time to kill the whole pool alone). 0 if it hurts none.
float rate_vs_pool(const CombatInput& in, int s, const Combatant& a, int air) noexcept;
/// Pool (count x hp) of side s's living groups that side `by` can hurt, by air (1), ground (0), all (-1).
float hurtable_pool(const CombatInput& in, int s, int air) noexcept;
/// Applies `damage` points to side s in target order, to groups matching `air` (-1 any), and
/// only those side `by` can hurt. Whole units die; a remainder lowers the group's average.
/// Returns the damage not absorbed.
float allocate_damage(CombatInput& in, int s, float damage, int air) noexcept;
/// True when a living, fighting suicide group (Scourge, Infested Terran) is in the fight.
bool has_suicide(const CombatInput& in) noexcept;
/// Frames between two attacks of `a` on `t` (at least 1). A unit's damage per frame times this
/// is one attack's damage with the DamageTable's overkill granularity kept (a Scourge's 110
/// cannot kill two 25-point Scourges): the first volley and the suicide strikes use it.
inline float cooldown_of(const CombatInput& in, const Combatant& a, const Combatant& t) noexcept {
  const Weapon* w = in.table->weapon(a.type, t.type);
  return static_cast<float>(w ? std::max(1, w->cooldown_frames) : 1);
}
/// The closed-form models' rule for suicide groups: before the rates are read, each strikes the
/// enemy groups in target order, as many units as each target's pool needs, until it or they
/// are spent; spent units are gone. (Decreased DPF strikes them as they arrive instead.)
void spend_suicide_attacks(CombatInput& in) noexcept;
/// `length_of(in)` for a closed-form model, read after the suicide groups have struck (on a copy:
/// predict_length leaves its input alone).
template <class LengthOf>
float length_after_suicides(const CombatInput& in, LengthOf length_of) noexcept {
  if (!has_suicide(in)) return length_of(in);
  CombatInput spent = in;
  spend_suicide_attacks(spent);
  return length_of(spent);
}
/// Winner from what is left: the side with living units when the other has none it can lose.
CombatResult finish(const CombatInput& in, float frames, bool finished) noexcept;
bool is_flyer(const CombatInput& in, const Combatant& c) noexcept;

}  // namespace staralgo::model::detail
