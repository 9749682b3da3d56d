// Helpers shared by the three combat models (internal).
#pragma once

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
/// One attack of one unit of suicide group `a` (side s) against `t`: its effective damage per
/// frame times its cooldown, so the overkill granularity of the DamageTable holds (a Scourge's
/// 110 cannot kill two 25-point Scourges). 0 if it cannot hurt `t`.
float suicide_attack(const CombatInput& in, int s, const Combatant& a, const Combatant& t) noexcept;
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
