// Sustained DPF: each side keeps its starting damage rate for the whole fight (docs/algorithms.md,
// "Combat models").
//
// Side s needs T_s frames to destroy everything of the other side it can hurt: ground-only and
// air-only shooters work on their pool, shooters with both weapons split their time between
// pools so both finish together (the balance is found by bisection). The fight lasts
// L = min(T_0, T_1); the slower side is destroyed and the winner loses the damage the loser
// dealt in L frames, whole units first in target order. Fixes against the original: the
// direction bug of the "slower pool" test, dual-weapon units keyed on either pool, the
// infinite length overflow, and armour/upgrades through the DamageTable.
#include <algorithm>
#include <cmath>
#include <limits>

#include "combat_common.h"

namespace staralgo::model {

namespace {

struct Rates {
  float ground = 0, air = 0;  // damage per frame into each pool
  float time = std::numeric_limits<float>::infinity();  // to destroy the other side
};

Rates side_rates(const CombatInput& in, int s) noexcept {
  const int o = 1 - s;
  const float G = detail::hurtable_pool(in, o, 0), A = detail::hurtable_pool(in, o, 1);
  float g = 0, a = 0, bg = 0, ba = 0;
  for (int i = 0; i < in.n[s]; ++i) {
    const Combatant& c = in.side[s][i];
    if (c.count <= 0 || !c.shoots) continue;
    const float rg = detail::rate_vs_pool(in, s, c, 0) * c.count, ra = detail::rate_vs_pool(in, s, c, 1) * c.count;
    if (rg > 0 && ra > 0) {
      bg += rg;
      ba += ra;
    } else {
      g += rg;
      a += ra;
    }
  }
  Rates r;
  auto t_of = [&](float x) {
    const float tg = G > 0 ? (g + x * bg > 0 ? G / (g + x * bg) : std::numeric_limits<float>::infinity()) : 0.0f;
    const float ta = A > 0 ? (a + (1 - x) * ba > 0 ? A / (a + (1 - x) * ba) : std::numeric_limits<float>::infinity()) : 0.0f;
    return std::pair{tg, ta};
  };
  float x = G <= 0 ? 0.0f : (A <= 0 ? 1.0f : 0.5f);
  if (G > 0 && A > 0 && (bg > 0 || ba > 0)) {
    float lo = 0, hi = 1;
    for (int it = 0; it < 30; ++it) {
      x = 0.5f * (lo + hi);
      auto [tg, ta] = t_of(x);
      if (tg > ta) lo = x; else hi = x;
    }
  }
  auto [tg, ta] = t_of(x);
  r.ground = g + x * bg;
  r.air = a + (1 - x) * ba;
  r.time = (G <= 0 && A <= 0) ? std::numeric_limits<float>::infinity() : std::max(tg, ta);
  return r;
}

class SustainedDpf final : public CombatModel {
 public:
  explicit SustainedDpf(CombatParams p) : CombatModel(p) {}
  CombatModelKind kind() const noexcept override { return CombatModelKind::kSustained; }

  float predict_length(const CombatInput& in) const noexcept override {
    return detail::length_after_suicides(in, [this](const CombatInput& x) { return length_of(x); });
  }

  float length_of(const CombatInput& in) const noexcept {
    const float l = std::min(side_rates(in, 0).time, side_rates(in, 1).time);
    return std::isfinite(l) ? std::min(l, static_cast<float>(params_.max_frames)) : l;
  }

  CombatResult simulate(CombatInput& in, float frames) const noexcept override {
    detail::spend_suicide_attacks(in);  // one strike each, at once: this model has no approach
    const Rates r0 = side_rates(in, 0), r1 = side_rates(in, 1);
    const float L = std::min(r0.time, r1.time);
    if (!std::isfinite(L)) return detail::finish(in, 0, true);  // nobody can hurt anybody
    const float limit = frames > 0 ? frames : static_cast<float>(params_.max_frames);
    if (limit >= L) {
      const bool tie = std::fabs(r0.time - r1.time) <= 1e-3f * L;
      // Damage to the winner first (computed before the loser's groups are removed).
      if (!tie) {
        const int winner = r0.time < r1.time ? 0 : 1;
        const Rates& lr = winner == 0 ? r1 : r0;
        detail::allocate_damage(in, winner, lr.ground * L, 0);
        detail::allocate_damage(in, winner, lr.air * L, 1);
        detail::allocate_damage(in, 1 - winner, std::numeric_limits<float>::max(), -1);
      } else {
        detail::allocate_damage(in, 0, std::numeric_limits<float>::max(), -1);
        detail::allocate_damage(in, 1, std::numeric_limits<float>::max(), -1);
      }
      return detail::finish(in, L, true);
    }
    detail::allocate_damage(in, 1, r0.ground * limit, 0);
    detail::allocate_damage(in, 1, r0.air * limit, 1);
    detail::allocate_damage(in, 0, r1.ground * limit, 0);
    detail::allocate_damage(in, 0, r1.air * limit, 1);
    return detail::finish(in, limit, false);
  }
};

}  // namespace

std::unique_ptr<CombatModel> make_sustained(CombatParams p) { return std::make_unique<SustainedDpf>(p); }

}  // namespace staralgo::model
