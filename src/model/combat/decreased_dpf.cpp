// Decreased DPF: an event-driven attrition model. Every shooting group focuses the first enemy
// group (in that enemy's target order) it can hurt; damage accrues continuously on each target
// group's front unit; the next event is the earliest unit death (or a group starting to fire
// after closing the range gap); after each death the rates are recomputed.
//
// Suicide groups (Scourge, Infested Terran) strike once when their approach is served, as many
// units as the target needs, and are consumed.
//
// Short-range groups (melee, Firebats) lose the walk to their next victim after each kill, as
// a duty cycle in their rate (CombatParams::retarget_range_px), and a group's wound carries from
// one call to the next (concentrate_wounds).
//
// Fixes against the original (docs/algorithms.md, "Combat models"): the elapsed time per step is the time to the
// *first* death, the frame budget is never overrun, damage on front units is kept (folded into
// the group's average when the call returns), units that cannot hit the current target pick
// another instead of idling, and armour/shields/upgrades come from the DamageTable.
#include <algorithm>
#include <cmath>
#include <limits>

#include "combat_common.h"

namespace staralgo::model {

namespace {

class DecreasedDpf final : public CombatModel {
 public:
  explicit DecreasedDpf(CombatParams p) : CombatModel(p) {}
  CombatModelKind kind() const noexcept override { return CombatModelKind::kDecreased; }

  float splash_multiplier(const CombatInput& in, const Combatant& a, const Combatant& t) const noexcept {
    if (params_.splash_weight <= 0 || t.count <= 1) return 1.0f;
    const Weapon* w = in.table->weapon(a.type, t.type);
    if (!w) return 1.0f;
    const bool splashes = w->splash == Splash::kRadial || w->splash == Splash::kEnemy ||
                          (w->splash == Splash::kAir && detail::is_flyer(in, t)) || a.type == 43 /* Mutalisk bounce */;
    return splashes ? 1.0f + params_.splash_weight * std::min(t.count - 1.0f, 3.0f) : 1.0f;
  }

  // Short-range groups walk to their next victim after each kill: the walk (the victim's width
  // over the attacker's speed, for the share of the group that stood around it) is folded into
  // the rate as a duty cycle — kill time / (kill time + walk) — so the rule has no memory and a
  // fight cut into steps loses nothing at the cuts. `unit_dpf` is one attacker's effective rate
  // against the victim (DamageTable::dpf).
  float walking_rate(const CombatInput& in, int s, const Combatant& a, const Combatant& victim, float unit_dpf,
                     float rate) const noexcept {
    if (params_.retarget_range_px <= 0 || rate <= 0) return rate;
    if (in.table->range_px(static_cast<Player>(s), a.type, victim.type) > params_.retarget_range_px) return rate;
    const UnitType& v = in.table->catalog().type(victim.type);
    const float speed = in.table->speed(static_cast<Player>(s), a.type);
    if (v.width_px <= 0 || speed <= 0) return rate;
    // The kill time of a fresh victim, not of the wounded average: a fight advanced in small
    // steps spreads its damage over the group's average, which must not slow the duty cycle.
    const float pool = static_cast<float>(std::max(1, v.max_pool()));
    // Around one victim stand at most `retarget_ring` attackers, and no more than the attacks it
    // takes to kill it: the model spends no damage past a kill (no overkill), so the rest of
    // the group strikes other victims and walks only after its own kills. Two Ultralisks kill a
    // Marine with one blow each; a third and fourth strike the next Marine instead of walking
    // with them. (The effective rate is pool / (attacks x cooldown), so the attacks are exact.)
    const float cooldown = detail::cooldown_of(in, a, victim);
    // unit_dpf > 0: rate > 0 comes from it.
    const float attacks = std::max(1.0f, std::round(pool / (unit_dpf * cooldown)));
    const float ring = std::min(params_.retarget_ring, attacks);
    const float walk = static_cast<float>(v.width_px) / speed * std::min(1.0f, ring / a.count);
    return rate * pool / (pool + rate * walk);
  }

  // Damage in this model lands on each group's front unit; a call ends by folding that wound
  // into the group's average pool, so the next call (the forward model advances fights in
  // steps) would otherwise hand the front unit the average and postpone every death — the
  // group would fight at full strength longer the finer the steps. A group whose missing pool
  // fits in one unit is therefore read back as whole units plus that wounded front unit; a
  // group more hurt than that (a snapshot of wounded units) keeps its average.
  static void concentrate_wounds(CombatInput& in) noexcept {
    for (int s = 0; s < 2; ++s)
      for (int i = 0; i < in.n[s]; ++i) {
        Combatant& c = in.side[s][i];
        if (c.count < 1 || c.front_damage > 0) continue;
        const float full = static_cast<float>(std::max(1, in.table->catalog().type(c.type).max_pool()));
        const float missing = (full - c.hp) * c.count;
        if (missing > 0 && missing < full) {
          c.hp = full;
          c.front_damage = missing;
        }
      }
  }

  CombatResult simulate(CombatInput& in, float frames) const noexcept override {
    const float limit = frames > 0 ? frames : static_cast<float>(params_.max_frames);
    constexpr float kInf = std::numeric_limits<float>::infinity();
    float time = 0;
    bool finished = false;
    float rate[2][kMaxGroups];
    float volley[2][kMaxGroups];  // pending first attacks; only the n[s] entries in use are zeroed
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < in.n[s]; ++j) volley[s][j] = 0;
    bool any_volley = false;
    concentrate_wounds(in);
    // Guard against pathological loops: every step kills a unit or activates a group.
    for (int step = 0; step < 100000; ++step) {
      if (in.alive(0) <= 0 || in.alive(1) <= 0) {
        finished = true;
        break;
      }
      for (int s = 0; s < 2; ++s)
        for (int j = 0; j < in.n[s]; ++j) rate[s][j] = 0;
      float next_activation = kInf;
      bool anyone_can_fire = false;
      for (int s = 0; s < 2; ++s) {
        const int o = 1 - s;
        for (int i = 0; i < in.n[s]; ++i) {
          Combatant& a = in.side[s][i];
          if (a.count <= 0 || !a.shoots) continue;
          int target = -1;
          float d = 0;
          for (int j = 0; j < in.n[o]; ++j) {
            if (in.side[o][j].count <= 0) continue;
            d = detail::dpf_of(in, s, a, in.side[o][j]);
            if (d > 0) {
              target = j;
              break;
            }
          }
          if (target < 0) continue;
          if (a.delay > time) {
            if (std::isfinite(a.delay)) {
              next_activation = std::min(next_activation, a.delay);
              anyone_can_fire = true;
            }
            continue;
          }
          anyone_can_fire = true;
          const float mult = splash_multiplier(in, a, in.side[o][target]);
          if (a.suicide) {
            // Each unit strikes once and is consumed: as many dive as the target still needs
            // after the strikes already on their way; the rest strike the next target once
            // these have landed (the pass after this one).
            const Combatant& t = in.side[o][target];
            const float per = d * mult * detail::cooldown_of(in, a, t);  // one strike
            const float left = t.count * t.hp - t.front_damage - volley[o][target];
            if (left > 0 && per > 0) {
              const float used = std::min(a.count, std::max(1.0f, std::ceil(left / per - 1e-4f)));
              volley[o][target] += used * per;
              a.count -= used;
              any_volley = true;
            }
            continue;  // no damage rate: a suicide unit has one attack
          }
          if (a.volley && params_.first_volley) {
            // The first attack lands now, whole: a unit in range fires at once.
            volley[o][target] += a.count * d * mult * detail::cooldown_of(in, a, in.side[o][target]);
            a.volley = false;
            any_volley = true;
          }
          rate[o][target] += walking_rate(in, s, a, in.side[o][target], d, a.count * d * mult);
        }
      }
      if (any_volley) {
        // Volleys are instantaneous: apply them and recompute the rates (targets may have
        // died) before time moves on.
        for (int s = 0; s < 2; ++s)
          for (int j = 0; j < in.n[s]; ++j) {
            if (volley[s][j] <= 0) continue;
            Combatant& t = in.side[s][j];
            t.front_damage += volley[s][j];
            while (t.count > 0 && t.front_damage >= t.hp * (1.0f - 1e-5f)) {
              t.count -= 1;
              t.front_damage = std::max(0.0f, t.front_damage - t.hp);
            }
            if (t.count <= 0) t.front_damage = 0;  // overkill on the last unit is lost
            volley[s][j] = 0;
          }
        any_volley = false;
        continue;
      }
      if (!anyone_can_fire) {
        finished = true;  // nobody can hurt anybody any more
        break;
      }
      float dt = std::min(next_activation - time, limit - time);
      for (int s = 0; s < 2; ++s)
        for (int j = 0; j < in.n[s]; ++j)
          if (rate[s][j] > 0) {
            const Combatant& t = in.side[s][j];
            dt = std::min(dt, std::max(0.0f, t.hp - t.front_damage) / rate[s][j]);
          }
      if (dt < 0) dt = 0;
      time += dt;
      for (int s = 0; s < 2; ++s)
        for (int j = 0; j < in.n[s]; ++j) {
          if (rate[s][j] <= 0) continue;
          Combatant& t = in.side[s][j];
          t.front_damage += rate[s][j] * dt;
          // Deaths (ties die together); relative epsilon absorbs float rounding.
          if (t.front_damage >= t.hp * (1.0f - 1e-5f)) {
            t.count -= 1;
            t.front_damage = 0;
          }
        }
      if (time >= limit) break;
    }
    // Keep partial damage: fold the front unit's wound into the group's average.
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < in.n[s]; ++j) {
        Combatant& t = in.side[s][j];
        if (t.count > 0 && t.front_damage > 0) t.hp -= t.front_damage / t.count;
        t.front_damage = 0;
        if (t.count < 0) t.count = 0;
      }
    return detail::finish(in, time, finished);
  }
};

}  // namespace

std::unique_ptr<CombatModel> make_decreased(CombatParams p) { return std::make_unique<DecreasedDpf>(p); }

}  // namespace staralgo::model
